#pragma once
// A test image written as a PNG into the test build's scratch folder (WSI_TEST_TMP_DIR), for tests
// that open it through the slide factory like a user's file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace wsi::test {

// `rgb` CV_8UC3 in RGB order; returns the file's path.
inline std::string writePng(const cv::Mat& rgb, const std::string& name) {
  std::filesystem::create_directories(WSI_TEST_TMP_DIR);
  const std::string path = std::string(WSI_TEST_TMP_DIR) + "/" + name;
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  EXPECT_TRUE(cv::imwrite(path, bgr)) << path;
  return path;
}

}  // namespace wsi::test
