#pragma once
// Helpers shared by the io tests: generated images and scratch files.
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace wsi::test {

// A smooth RGB pattern (JPEG-friendly) with some structure, deterministic.
inline cv::Mat patternImage(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    auto* p = img.ptr<uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      p[3 * x] = uint8_t(128 + 100 * std::sin(x / 37.0));
      p[3 * x + 1] = uint8_t(128 + 100 * std::cos(y / 23.0));
      p[3 * x + 2] = uint8_t(128 + 90 * std::sin((x + 2 * y) / 51.0));
    }
  }
  return img;
}

inline double meanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3.0;
}

// A fresh scratch folder under WSI_TEST_TMP_DIR for one test.
inline std::string scratchDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(WSI_TEST_TMP_DIR) / "io" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace wsi::test
