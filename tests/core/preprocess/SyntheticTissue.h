#pragma once
// Small synthetic tissue images for the preprocessing, segmentation and whole-tissue tests: an
// irregular blob with internal structure (dark glands, white lumina) on a white background.
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/common/Transform.h"

namespace wsi::test {

inline std::vector<cv::Point> blobOutline(cv::Point2d centre, double radius, cv::RNG& rng) {
  const double a = rng.uniform(0.0, 6.28), b = rng.uniform(0.0, 6.28);
  std::vector<cv::Point> pts;
  for (int i = 0; i < 180; ++i) {
    const double phi = i * 2 * M_PI / 180;
    const double r = radius * (1 + 0.18 * std::sin(3 * phi + a) + 0.08 * std::sin(5 * phi + b) + 0.1 * std::cos(phi));
    pts.emplace_back(cvRound(centre.x + r * std::cos(phi)), cvRound(centre.y + 0.8 * r * std::sin(phi)));
  }
  return pts;
}

// RGB (R,G,B) CV_8UC3, white background, no noise; `maskOut` gets the blob (0/255).
inline cv::Mat drawTissue(cv::Size size, cv::Point2d centre, double radius, uint64_t seed, cv::Mat* maskOut = nullptr) {
  cv::RNG rng(seed);
  cv::Mat img(size, CV_8UC3, cv::Scalar(245, 245, 245));
  const std::vector<cv::Point> outline = blobOutline(centre, radius, rng);
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(205, 150, 175), cv::LINE_AA);
  for (int i = 0; i < 14; ++i) {  // internal structure, kept well inside the outline
    const double ang = rng.uniform(0.0, 2 * M_PI), dist = rng.uniform(0.0, 0.55) * radius;
    const cv::Point c(cvRound(centre.x + dist * std::cos(ang)), cvRound(centre.y + 0.8 * dist * std::sin(ang)));
    const cv::Size axes(cvRound(radius * rng.uniform(0.04, 0.16)), cvRound(radius * rng.uniform(0.03, 0.1)));
    const cv::Scalar colour = i % 3 == 2 ? cv::Scalar(240, 238, 240) : cv::Scalar(130, 80, 60);
    cv::ellipse(img, c, axes, rng.uniform(0.0, 180.0), 0, 360, colour, cv::FILLED, cv::LINE_AA);
  }
  if (maskOut) {
    *maskOut = cv::Mat::zeros(size, CV_8U);
    cv::fillPoly(*maskOut, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255));
  }
  return img;
}

inline void addNoise(cv::Mat& rgb, double sigma, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat noise(rgb.size(), CV_32FC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3);
  f += noise;
  f.convertTo(rgb, CV_8UC3);
}

// The image seen through `fixedToMoving` (a point p of `rgb` lands at fixedToMoving(p)); white outside.
inline cv::Mat warpRgb(const cv::Mat& rgb, const Transform& fixedToMoving, cv::Size outSize) {
  cv::Mat out;
  cv::warpAffine(rgb, out, toCvAffine(fixedToMoving), outSize, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(245, 245, 245));
  return out;
}

}  // namespace wsi::test
