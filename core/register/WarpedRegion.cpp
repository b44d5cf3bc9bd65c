#include "core/register/WarpedRegion.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wsi {
namespace {

cv::Size outputSize(const cv::Rect2d& r, double ds) {
  return {std::max(1, int(std::lround(r.width / ds))), std::max(1, int(std::lround(r.height / ds)))};
}

// Output pixel (u, v) -> reference level-0 point (x0, y0) + pixel centre of (u, v) at `ds`
// (Transform.h pixelScale) -> slide level-0 point.
Transform outputToSource(const Transform& toRef, double ds, const cv::Rect2d& refRect0) {
  return toRef.inverse() * rigid(0, refRect0.x, refRect0.y) * pixelScale(ds);
}

// Bounding box (level-0 px of the source) of the output rectangle mapped back into the source.
cv::Rect2d sourceBounds(const Transform& outToSrc, cv::Size size) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(size.width, 0), cv::Point2d(0, size.height),
                              cv::Point2d(size.width, size.height)}) {
    const cv::Point2d p = apply(outToSrc, c);
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

cv::Mat renderWarped(const SlideSource& slide, const Transform& toRef, double downsample, const cv::Rect2d& refRect0) {
  const cv::Size size = outputSize(refRect0, downsample);
  const Transform outToSrc = outputToSource(toRef, downsample, refRect0);
  const cv::Rect2d b = sourceBounds(outToSrc, size);
  const cv::Size full = slide.levelSize(0);
  // Read with a margin of 2 output px for interpolation, clipped to the slide (outside is white).
  const double m = 2 * downsample;
  // The read starts on the global grid of `downsample` (multiples of it), so that neighbouring
  // renders (bands, tiles) sample the source identically and pyramid-aligned reads stay aligned.
  const auto snap = [downsample](double v) { return int(std::floor(std::floor(v / downsample) * downsample)); };
  const int sx0 = std::max(0, snap(b.x - m)), sy0 = std::max(0, snap(b.y - m));
  const int sx1 = std::min(full.width, int(std::ceil(b.x + b.width + m)));
  const int sy1 = std::min(full.height, int(std::ceil(b.y + b.height + m)));
  cv::Mat out(size, CV_8UC3, cv::Scalar::all(255));
  if (sx1 <= sx0 || sy1 <= sy0) return out;
  const cv::Rect src0(sx0, sy0, sx1 - sx0, sy1 - sy0);
  const cv::Mat src = slide.readRegionAt(downsample, src0);
  // readRegionAt samples exactly every `downsample` level-0 px from (sx0, sy0) (its size is only
  // rounded), so source pixel (a, b) is centred on (sx0, sy0) + pixelScale(downsample)·(a, b).
  const Transform outToSrcPix = pixelScale(1.0 / downsample) * rigid(0, -sx0, -sy0) * outToSrc;
  cv::warpAffine(src, out, toCvAffine(outToSrcPix), size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar::all(255));
  return out;
}

cv::Mat renderWarpedMask(const cv::Mat& mask, cv::Point offset0, const Transform& toRef, double downsample,
                         const cv::Rect2d& refRect0) {
  const cv::Size size = outputSize(refRect0, downsample);
  Transform shift = Transform::Identity();
  shift(0, 2) = -offset0.x;
  shift(1, 2) = -offset0.y;
  const Transform outToMask = shift * outputToSource(toRef, downsample, refRect0);
  cv::Mat out(size, CV_8U, cv::Scalar(0));
  if (mask.empty()) return out;
  cv::warpAffine(mask, out, toCvAffine(outToMask), size, cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar(0));
  return out;
}

cv::Mat luminance(const cv::Mat& rgb) {
  cv::Mat grey, f;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(f, CV_32F);
  return f;
}

}  // namespace wsi
