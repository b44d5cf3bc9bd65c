#include "core/common/Transform.h"

#include <cmath>

namespace wsi {

Transform rigid(double theta, double tx, double ty) {
  const double c = std::cos(theta), s = std::sin(theta);
  Transform t;
  t << c, -s, tx, s, c, ty, 0, 0, 1;
  return t;
}

Transform rigidAbout(double theta, double cx, double cy, double tx, double ty) {
  return rigid(0, cx + tx, cy + ty) * rigid(theta, 0, 0) * rigid(0, -cx, -cy);
}

Transform pixelScale(double s) {
  Transform t = Transform::Identity();
  t(0, 0) = t(1, 1) = s;
  t(0, 2) = t(1, 2) = 0.5 * (s - 1.0);
  return t;
}

Transform levelToLevel0(const Transform& atLevel, double downsample) {
  return pixelScale(downsample) * atLevel * pixelScale(1.0 / downsample);
}

Transform level0ToLevel(const Transform& atLevel0, double downsample) {
  return levelToLevel0(atLevel0, 1.0 / downsample);
}

Eigen::Vector2d apply(const Transform& t, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = t * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return q.head<2>() / q.z();
}

cv::Point2d apply(const Transform& t, const cv::Point2d& p) {
  const Eigen::Vector2d q = apply(t, Eigen::Vector2d(p.x, p.y));
  return {q.x(), q.y()};
}

double rotationAngle(const Transform& t) { return std::atan2(t(1, 0) - t(0, 1), t(0, 0) + t(1, 1)); }

Eigen::Vector2d translation(const Transform& t) { return {t(0, 2), t(1, 2)}; }

cv::Mat toCvAffine(const Transform& t) {
  cv::Mat m(2, 3, CV_64F);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = t(r, c);
  return m;
}

Transform fromCvAffine(const cv::Mat& m23) {
  cv::Mat m;
  m23.convertTo(m, CV_64F);
  Transform t = Transform::Identity();
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) t(r, c) = m.at<double>(r, c);
  return t;
}

bool isFinite(const Transform& t) { return t.allFinite(); }

}  // namespace wsi
