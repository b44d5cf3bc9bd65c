#include "core/lumen/LumenShape.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/stain/StainSeparation.h"

namespace wsi {

cv::Mat totalOpticalDensity(const cv::Mat& rgb) { return 3.0 * meanOpticalDensity(rgb); }

cv::Mat tissueScore(const cv::Mat& rgb, double sigmaPx, double textureWeight) {
  const cv::Mat od = totalOpticalDensity(rgb);
  // Texture as the local mean of |OD − its 5×5 median|: fine strokes, nuclei and fibres leave a
  // residual, a straight lumen edge does not (a local standard deviation would rise along every
  // edge and pull the outline into the lumen).
  cv::Mat median, residual, mean, texture;
  cv::medianBlur(od, median, 5);
  cv::absdiff(od, median, residual);
  cv::GaussianBlur(od, mean, cv::Size(), sigmaPx, sigmaPx, cv::BORDER_REFLECT);
  cv::GaussianBlur(residual, texture, cv::Size(), sigmaPx, sigmaPx, cv::BORDER_REFLECT);
  return mean + textureWeight * texture;
}

cv::Mat gradientMagnitude(const cv::Mat& image) {
  cv::Mat gx, gy, mag;
  cv::Sobel(image, gx, CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REFLECT);
  cv::Sobel(image, gy, CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REFLECT);
  cv::magnitude(gx, gy, mag);
  return mag;
}

namespace {

double maskedMedian(const cv::Mat& values, const cv::Mat& mask) {
  std::vector<float> v;
  for (int y = 0; y < values.rows; ++y)
    for (int x = 0; x < values.cols; ++x)
      if (mask.at<uchar>(y, x)) v.push_back(values.at<float>(y, x));
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

cv::Mat snapToEdge(const cv::Mat& od, const cv::Mat& mask, int reach) {
  if (reach <= 0 || cv::countNonZero(mask) == 0) return mask;
  cv::Mat fine, outer, core, ring;
  cv::GaussianBlur(od, fine, cv::Size(), 1.0, 1.0, cv::BORDER_REFLECT);
  cv::dilate(mask, outer, disk(reach));
  cv::erode(mask, core, disk(reach));
  if (cv::countNonZero(core) == 0) return mask;
  cv::dilate(mask, ring, disk(reach + 2));
  ring &= ~mask;
  const double mid = 0.5 * (maskedMedian(fine, mask) + maskedMedian(fine, ring));
  const cv::Mat band = outer & ~core;
  return connectedTo(core | (band & (fine < mid)), core);
}

cv::Mat connectedTo(const cv::Mat& mask, const cv::Mat& core) {
  cv::Mat labels;
  const int n = cv::connectedComponents(mask, labels, 4, CV_32S);
  std::vector<bool> keep(size_t(n), false);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (core.at<uchar>(y, x)) keep[size_t(labels.at<int>(y, x))] = true;
  keep[0] = false;
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8UC1);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (keep[size_t(labels.at<int>(y, x))]) out.at<uchar>(y, x) = 255;
  return out;
}

cv::Mat disk(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

cv::Mat fillHoles(const cv::Mat& mask) {
  cv::Mat padded;
  cv::copyMakeBorder(mask != 0, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));
  const cv::Mat outside = padded(cv::Rect(1, 1, mask.cols, mask.rows)) == 128;
  return ~outside;
}

cv::Point interiorPoint(const cv::Mat& mask) {
  if (mask.empty() || cv::countNonZero(mask) == 0) return {-1, -1};
  cv::Mat padded, dist;
  // Padded so that a lumen cut by the ROI border still has its deepest point inside, not on the cut.
  cv::copyMakeBorder(mask != 0, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(padded, dist, cv::DIST_L2, 3);
  cv::Point at;
  cv::minMaxLoc(dist, nullptr, nullptr, nullptr, &at);
  return at - cv::Point(1, 1);
}

MaskShape measureMask(const cv::Mat& mask, const cv::Mat& gradient) {
  MaskShape s;
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(mask != 0, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (outlines.empty()) return s;
  const auto& c = *std::max_element(outlines.begin(), outlines.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  s.area = cv::countNonZero(mask);
  std::vector<cv::Point> hull;
  cv::convexHull(c, hull);
  // Outline areas (polygon through the boundary pixel centres) for both, so a disk has solidity ~1.
  const double hullArea = cv::contourArea(hull);
  s.solidity = hullArea > 0 ? std::min(1.0, cv::contourArea(c) / hullArea) : 1.0;
  int onBorder = 0;
  double edge = 0;
  for (const cv::Point& p : c) {
    onBorder += p.x == 0 || p.y == 0 || p.x == mask.cols - 1 || p.y == mask.rows - 1;
    if (!gradient.empty()) edge += gradient.at<float>(p);
  }
  s.borderFraction = double(onBorder) / double(c.size());
  s.edgeStrength = edge / double(c.size());
  return s;
}

}  // namespace wsi
