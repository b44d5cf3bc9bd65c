#pragma once
// SlideSource over a plain PNG/JPEG/TIFF/BMP image decoded whole by OpenCV, with a lazy pyramid
// (factor 2 per level, down to about 256 px, each level made on first use).
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/io/SlideSource.h"

namespace wsi {

// Format and dimensions read from the file header without decoding the pixels.
struct ImageHeader {
  std::string format;  // "png", "jpeg", "tiff", "bmp"
  int64_t width = 0;
  int64_t height = 0;
  double mpp = 0;  // from TIFF resolution tags when present, else 0
};

// Recognises the format by its magic bytes; nullopt if it is none of the plain image formats.
// Throws IoError when the header is recognised but damaged (e.g. a truncated TIFF header).
std::optional<ImageHeader> probeImageHeader(const std::string& path);

// True when a JPEG's markers, walked through its entropy-coded scans, reach the end-of-image
// marker. libjpeg (and so OpenCV) decodes a JPEG cut short with only a warning and fills the
// missing part grey; this tells a truncated file from a complete one without decoding it.
bool jpegReachesEndMarker(const std::string& path);

class ImageSource : public SlideSource {
 public:
  // Checks the header size limits (kMaxPlainPixels, kMaxSlideSide), then decodes. Throws IoError.
  explicit ImageSource(std::string path);
  // Wraps an RGB CV_8UC3 image already in memory (tests, synthetic data).
  ImageSource(std::string name, cv::Mat rgb, std::optional<double> mpp = std::nullopt);

  const std::string& path() const override { return m_path; }
  std::string vendor() const override { return "image"; }
  int levelCount() const override { return int(m_sizes.size()); }
  SlideLevel level(int index) const override;
  std::optional<double> mppX() const override { return m_mpp; }
  std::optional<double> mppY() const override { return m_mpp; }
  std::map<std::string, std::string> properties() const override { return m_properties; }
  cv::Mat readRegion(int level, const cv::Rect& rect) const override;

 private:
  void init(cv::Mat rgb);
  const cv::Mat& levelImage(int index) const;

  std::string m_path;
  std::optional<double> m_mpp;
  std::map<std::string, std::string> m_properties;
  std::vector<cv::Size> m_sizes;
  mutable std::vector<cv::Mat> m_levels;
  mutable std::unique_ptr<std::once_flag[]> m_once;
};

}  // namespace wsi
