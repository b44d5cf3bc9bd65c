#include "core/io/ImageSource.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"

namespace wsi {

namespace {

constexpr int kSmallestLevelSide = 256;

void checkClaimedSize(const std::string& path, int64_t w, int64_t h) {
  if (w <= 0 || h <= 0) throw IoError(path, "image header has no valid size (damaged file)");
  if (w > kMaxSlideSide || h > kMaxSlideSide || w * h > kMaxPlainPixels) {
    throw IoError(path, "claimed size " + std::to_string(w) + " x " + std::to_string(h) +
                            " px is too large for a plain image (at most " + std::to_string(kMaxPlainPixels) +
                            " px; convert it to a tiled pyramidal TIFF)");
  }
}

}  // namespace

ImageSource::ImageSource(std::string path) : m_path(std::move(path)) {
  const std::optional<ImageHeader> hdr = probeImageHeader(m_path);
  if (!hdr) throw IoError(m_path, "not a slide or image (unrecognised format)");
  checkClaimedSize(m_path, hdr->width, hdr->height);
  if (hdr->format == "jpeg" && !jpegReachesEndMarker(m_path))
    throw IoError(m_path, "JPEG data ends before its end-of-image marker (truncated file)");
  cv::Mat bgr;
  try {
    bgr = cv::imread(m_path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw IoError(m_path, "cannot decode " + hdr->format + " image: " + e.what());
  }
  if (bgr.empty()) throw IoError(m_path, "cannot decode " + hdr->format + " image (truncated or damaged file)");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  if (hdr->mpp > 0) m_mpp = hdr->mpp;
  m_properties["image.format"] = hdr->format;
  init(std::move(rgb));
}

ImageSource::ImageSource(std::string name, cv::Mat rgb, std::optional<double> mpp)
    : m_path(std::move(name)), m_mpp(mpp) {
  if (rgb.empty() || rgb.type() != CV_8UC3) throw UsageError(m_path, "ImageSource needs a non-empty CV_8UC3 image");
  m_properties["image.format"] = "memory";
  init(std::move(rgb));
}

void ImageSource::init(cv::Mat rgb) {
  cv::Size s = rgb.size();
  m_sizes.push_back(s);
  while (std::max(s.width, s.height) > kSmallestLevelSide) {
    s = cv::Size((s.width + 1) / 2, (s.height + 1) / 2);
    m_sizes.push_back(s);
  }
  m_levels.resize(m_sizes.size());
  m_levels[0] = std::move(rgb);
  m_once = std::make_unique<std::once_flag[]>(m_sizes.size());
  m_properties["image.width"] = std::to_string(m_sizes[0].width);
  m_properties["image.height"] = std::to_string(m_sizes[0].height);
}

SlideLevel ImageSource::level(int index) const {
  if (index < 0 || index >= levelCount()) {
    throw UsageError(
        m_path, "level " + std::to_string(index) + " out of range (image has " + std::to_string(levelCount()) + ")");
  }
  const cv::Size s = m_sizes[size_t(index)];
  const double ds = 0.5 * (double(m_sizes[0].width) / s.width + double(m_sizes[0].height) / s.height);
  return {s.width, s.height, ds};
}

const cv::Mat& ImageSource::levelImage(int index) const {
  if (index == 0) return m_levels[0];
  std::call_once(m_once[size_t(index)], [&] {
    const cv::Mat& prev = levelImage(index - 1);
    const cv::Size target = m_sizes[size_t(index)];
    cv::Mat src = prev;
    if (prev.cols % 2 || prev.rows % 2) {  // replicate the last row/column so 2x2 averaging is exact
      cv::copyMakeBorder(prev, src, 0, prev.rows % 2, 0, prev.cols % 2, cv::BORDER_REPLICATE);
    }
    cv::Mat half;
    cv::resize(src, half, target, 0, 0, cv::INTER_AREA);
    m_levels[size_t(index)] = std::move(half);
  });
  return m_levels[size_t(index)];
}

cv::Mat ImageSource::readRegion(int lv, const cv::Rect& rect) const {
  const SlideLevel l = level(lv);
  if (rect.width <= 0 || rect.height <= 0) throw UsageError(m_path, "empty region");
  if (int64_t(rect.width) * rect.height > (int64_t(1) << 28))
    throw UsageError(m_path, "region is too large for one read");
  const cv::Rect inside = rect & cv::Rect(0, 0, int(l.width), int(l.height));
  if (inside == rect) return levelImage(lv)(rect).clone();
  cv::Mat out(rect.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  if (!inside.empty()) levelImage(lv)(inside).copyTo(out(inside - rect.tl()));
  return out;
}

}  // namespace wsi
