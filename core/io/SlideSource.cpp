#include "core/io/SlideSource.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {

namespace {

// Exact area (box) resampling weights along one axis: output pixel i covers the source interval
// [origin + i*scale, origin + (i+1)*scale) of a patch with `srcLen` pixels.
struct AxisWeights {
  std::vector<int> first;      // first source index per output pixel
  std::vector<int> count;      // number of source pixels per output pixel
  std::vector<int> offset;     // start of this output pixel's weights in `weights`
  std::vector<float> weights;  // normalised
};

AxisWeights boxWeights(int outLen, double origin, double scale, int srcLen) {
  AxisWeights w;
  w.first.resize(outLen);
  w.count.resize(outLen);
  w.offset.resize(outLen);
  for (int i = 0; i < outLen; ++i) {
    const double a = std::clamp(origin + i * scale, 0.0, double(srcLen));
    const double b = std::clamp(origin + (i + 1) * scale, 0.0, double(srcLen));
    int j0 = std::min(int(std::floor(a)), srcLen - 1);
    int j1 = std::max(int(std::ceil(b)), j0 + 1);
    j1 = std::min(j1, srcLen);
    w.first[i] = j0;
    w.count[i] = j1 - j0;
    w.offset[i] = int(w.weights.size());
    double total = 0;
    for (int j = j0; j < j1; ++j) total += std::max(0.0, std::min(b, j + 1.0) - std::max(a, double(j)));
    for (int j = j0; j < j1; ++j) {
      const double cover = std::max(0.0, std::min(b, j + 1.0) - std::max(a, double(j)));
      w.weights.push_back(total > 0 ? float(cover / total) : float(1.0 / (j1 - j0)));
    }
  }
  return w;
}

// Separable exact area resampling of an RGB patch (CV_8UC3) to `outSize`.
cv::Mat boxResample(const cv::Mat& src, cv::Size outSize, cv::Point2d origin, double scale) {
  const AxisWeights wx = boxWeights(outSize.width, origin.x, scale, src.cols);
  const AxisWeights wy = boxWeights(outSize.height, origin.y, scale, src.rows);
  cv::Mat horiz(src.rows, outSize.width, CV_32FC3);
  for (int r = 0; r < src.rows; ++r) {
    const uint8_t* s = src.ptr<uint8_t>(r);
    float* d = horiz.ptr<float>(r);
    for (int i = 0; i < outSize.width; ++i) {
      float acc[3] = {0, 0, 0};
      const float* wt = &wx.weights[wx.offset[i]];
      for (int k = 0; k < wx.count[i]; ++k) {
        const uint8_t* p = s + 3 * (wx.first[i] + k);
        acc[0] += wt[k] * p[0];
        acc[1] += wt[k] * p[1];
        acc[2] += wt[k] * p[2];
      }
      d[3 * i] = acc[0];
      d[3 * i + 1] = acc[1];
      d[3 * i + 2] = acc[2];
    }
  }
  cv::Mat out(outSize, CV_8UC3);
  std::vector<float> acc(size_t(outSize.width) * 3);
  for (int i = 0; i < outSize.height; ++i) {
    std::fill(acc.begin(), acc.end(), 0.f);
    const float* wt = &wy.weights[wy.offset[i]];
    for (int k = 0; k < wy.count[i]; ++k) {
      const float* h = horiz.ptr<float>(wy.first[i] + k);
      for (size_t c = 0; c < acc.size(); ++c) acc[c] += wt[k] * h[c];
    }
    uint8_t* d = out.ptr<uint8_t>(i);
    for (size_t c = 0; c < acc.size(); ++c) d[c] = cv::saturate_cast<uint8_t>(acc[c]);
  }
  return out;
}

bool nearInt(double v) { return std::abs(v - std::round(v)) < 1e-6; }

}  // namespace

cv::Size SlideSource::levelSize(int index) const {
  const SlideLevel l = level(index);
  return {int(l.width), int(l.height)};
}

int SlideSource::bestLevelForDownsample(double downsample) const {
  int best = 0;
  for (int i = 1; i < levelCount(); ++i) {
    if (level(i).downsample <= downsample * (1 + 1e-9)) best = i;
  }
  return best;
}

namespace {

// How one readRegionAt call maps onto its pyramid level.
struct ResamplePlan {
  int level;
  double scale;        // level pixels per output pixel
  cv::Point2d origin;  // region origin in level pixels
  cv::Size outSize;
  double widthL() const { return outSize.width * scale; }
  double heightL() const { return outSize.height * scale; }
};

// Pixel-aligned region with whole sizes: OpenCV's resize does the same area average, faster.
bool alignedRead(const SlideSource& s, const ResamplePlan& p, cv::Mat& out) {
  const double wL = p.widthL(), hL = p.heightL();
  if (!nearInt(p.origin.x) || !nearInt(p.origin.y) || !nearInt(wL) || !nearInt(hL) || wL * hL >= double(1 << 26)) {
    return false;
  }
  const cv::Rect r(int(std::lround(p.origin.x)), int(std::lround(p.origin.y)), int(std::lround(wL)),
                   int(std::lround(hL)));
  cv::Mat patch = s.readRegion(p.level, r);
  if (patch.size() == p.outSize) {
    out = patch;
  } else {
    cv::resize(patch, out, p.outSize, 0, 0, p.scale >= 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  return true;
}

// Upsampling beyond level 0: bilinear with the exact pixel mapping.
cv::Mat upsampledRead(const SlideSource& s, const ResamplePlan& p) {
  const int x0 = int(std::floor(p.origin.x)) - 1, y0 = int(std::floor(p.origin.y)) - 1;
  const cv::Rect r(x0, y0, int(std::ceil(p.widthL())) + 3, int(std::ceil(p.heightL())) + 3);
  const cv::Mat patch = s.readRegion(p.level, r);
  // output pixel centre u + 0.5 samples the source at (u + 0.5) * scale - 0.5 + origin - x0
  const cv::Matx23d m(p.scale, 0, 0.5 * p.scale - 0.5 + p.origin.x - x0, 0, p.scale,
                      0.5 * p.scale - 0.5 + p.origin.y - y0);
  cv::Mat out;
  cv::warpAffine(patch, out, m, p.outSize, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return out;
}

// General downsampling: exact box filter, in bands of output rows so memory stays bounded.
cv::Mat boxRead(const SlideSource& s, const ResamplePlan& p) {
  cv::Mat out(p.outSize, CV_8UC3);
  const int x0 = int(std::floor(p.origin.x));
  const int x1 = int(std::ceil(p.origin.x + p.widthL()));
  const int bandOut = std::max(1, int((double(1 << 24) / std::max(1, x1 - x0)) / (p.scale + 1)));
  for (int v0 = 0; v0 < p.outSize.height; v0 += bandOut) {
    const int v1 = std::min(p.outSize.height, v0 + bandOut);
    const double ya = p.origin.y + v0 * p.scale, yb = p.origin.y + v1 * p.scale;
    const int y0 = int(std::floor(ya)), y1 = std::max(y0 + 1, int(std::ceil(yb)));
    const cv::Mat patch = s.readRegion(p.level, cv::Rect(x0, y0, x1 - x0, y1 - y0));
    boxResample(patch, cv::Size(p.outSize.width, v1 - v0), {p.origin.x - x0, ya - y0}, p.scale)
        .copyTo(out.rowRange(v0, v1));
  }
  return out;
}

}  // namespace

cv::Mat SlideSource::readRegionAt(double downsample, const cv::Rect& rect0) const {
  if (!(downsample > 0) || !std::isfinite(downsample)) throw UsageError(path(), "downsample must be > 0");
  if (rect0.width <= 0 || rect0.height <= 0) throw UsageError(path(), "empty region");
  ResamplePlan p;
  p.outSize = cv::Size(std::max(1, int(std::lround(rect0.width / downsample))),
                       std::max(1, int(std::lround(rect0.height / downsample))));
  if (double(p.outSize.area()) > double(1 << 28)) throw UsageError(path(), "requested region is too large");
  p.level = bestLevelForDownsample(downsample);
  const double dsL = level(p.level).downsample;
  p.scale = downsample / dsL;
  p.origin = cv::Point2d(rect0.x / dsL, rect0.y / dsL);
  cv::Mat out;
  if (alignedRead(*this, p, out)) return out;
  return p.scale < 1 ? upsampledRead(*this, p) : boxRead(*this, p);
}

cv::Mat SlideSource::thumbnail(int maxSide, double* downsampleOut) const {
  if (maxSide <= 0) throw UsageError(path(), "thumbnail size must be > 0");
  const SlideLevel l0 = level(0);
  const double ds = std::max(1.0, double(std::max(l0.width, l0.height)) / maxSide);
  if (downsampleOut) *downsampleOut = ds;
  return readRegionAt(ds, cv::Rect(0, 0, int(l0.width), int(l0.height)));
}

}  // namespace wsi
