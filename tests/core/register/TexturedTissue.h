#pragma once
// A textured "tissue" image for the regional tests: blobs of several sizes and greys on a pale
// background, RGB, deterministic for a seed.
#include <random>

#include <opencv2/imgproc.hpp>

namespace wsi::test {

inline cv::Mat texturedImage(cv::Size size, unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat img(size, CV_8UC3, cv::Scalar(230, 200, 210));
  std::uniform_int_distribution<int> x(0, size.width - 1), y(0, size.height - 1), r(2, 14), c(40, 200);
  for (int i = 0; i < size.area() / 150; ++i) {
    const int g = c(rng);
    cv::circle(img, {x(rng), y(rng)}, r(rng), cv::Scalar(g, g * 0.7, 150 + g / 4), cv::FILLED, cv::LINE_AA);
  }
  cv::GaussianBlur(img, img, {3, 3}, 0.8);
  return img;
}

}  // namespace wsi::test
