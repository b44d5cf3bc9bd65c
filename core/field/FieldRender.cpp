#include "core/field/FieldRender.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wsi {

cv::Mat renderThroughField(const SlideSource& slide, const SectionField& field, double ds, const cv::Rect2d& r) {
  const cv::Size size(std::max(1, int(std::lround(r.width / ds))), std::max(1, int(std::lround(r.height / ds))));
  // Source level-0 position of every output pixel centre (Transform.h pixelScale).
  cv::Mat map0(size, CV_64FC2);
  const double half = 0.5 * (ds - 1);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int v = 0; v < size.height; ++v) {
    auto* row = map0.ptr<cv::Vec2d>(v);
    for (int u = 0; u < size.width; ++u) {
      const Eigen::Vector2d s = field.toSection({r.x + ds * u + half, r.y + ds * v + half});
      row[u] = cv::Vec2d(s.x(), s.y());
      x0 = std::min(x0, s.x()), y0 = std::min(y0, s.y()), x1 = std::max(x1, s.x()), y1 = std::max(y1, s.y());
    }
  }
  cv::Mat out(size, CV_8UC3, cv::Scalar::all(255));
  const cv::Size full = slide.levelSize(0);
  const double m = 2 * ds;
  // Reads start on the global grid of `ds`, as renderWarped's do, so neighbouring blocks sample alike.
  const auto snap = [ds](double v) { return int(std::floor(std::floor(v / ds) * ds)); };
  const int sx0 = std::max(0, snap(x0 - m)), sy0 = std::max(0, snap(y0 - m));
  const int sx1 = std::min(full.width, int(std::ceil(x1 + m))), sy1 = std::min(full.height, int(std::ceil(y1 + m)));
  if (sx1 <= sx0 || sy1 <= sy0) return out;
  const cv::Mat src = slide.readRegionAt(ds, cv::Rect(sx0, sy0, sx1 - sx0, sy1 - sy0));
  // Source pixel (a, b) is centred on (sx0, sy0) + ds·(a, b) + (ds − 1)/2.
  cv::Mat mapPix(size, CV_32FC2);
  for (int v = 0; v < size.height; ++v) {
    const auto* in = map0.ptr<cv::Vec2d>(v);
    auto* o = mapPix.ptr<cv::Vec2f>(v);
    for (int u = 0; u < size.width; ++u)
      o[u] = cv::Vec2f(float((in[u][0] - sx0 - half) / ds), float((in[u][1] - sy0 - half) / ds));
  }
  cv::remap(src, out, mapPix, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(255));
  return out;
}

}  // namespace wsi
