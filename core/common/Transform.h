#pragma once
// Every transform is a 3x3 homogeneous matrix in level-0 pixel coordinates mapping a point of
// slice i into the reference frame. Level conversion lives here and nowhere else.
#include <Eigen/Core>
#include <Eigen/LU>  // inverse()
#include <opencv2/core.hpp>

namespace wsi {

using Transform = Eigen::Matrix3d;

inline Transform identity() { return Transform::Identity(); }

// Rigid transform: rotate by theta (radians, counter-clockwise in image coordinates with y down
// this is a clockwise turn on screen) about the origin, then translate by (tx, ty).
Transform rigid(double theta, double tx, double ty);
// Rotation by theta about the point (cx, cy), then translation by (tx, ty).
Transform rigidAbout(double theta, double cx, double cy, double tx, double ty);

// Pixel centres: pixel j of an image sampled every `s` px of a finer grid (pixel 0 covering the
// fine px [0, s)) is centred on the fine coordinate s·j + (s − 1)/2. pixelScale(s) maps coarse px
// to fine px; pixelScale(1/s) = pixelScale(s)⁻¹ (the direction cv::resize by a factor uses).
Transform pixelScale(double s);

// A transform expressed at one level (pixel size `downsample` level-0 px) to level 0 and back:
// T0 = S · T · S⁻¹ with S = pixelScale(downsample).
Transform levelToLevel0(const Transform& atLevel, double downsample);
Transform level0ToLevel(const Transform& atLevel0, double downsample);

// Composition in the paper's order F* = F0 · F1 · … · Fk: apply Fk first. `compose(a, b)` = a·b.
inline Transform compose(const Transform& a, const Transform& b) { return a * b; }

Eigen::Vector2d apply(const Transform& t, const Eigen::Vector2d& p);
cv::Point2d apply(const Transform& t, const cv::Point2d& p);

// Rotation angle (radians) and translation of a (near-)rigid transform.
double rotationAngle(const Transform& t);
Eigen::Vector2d translation(const Transform& t);

// 2x3 matrix for cv::warpAffine (destination->source needs WARP_INVERSE_MAP or the inverse).
cv::Mat toCvAffine(const Transform& t);
Transform fromCvAffine(const cv::Mat& m23);

bool isFinite(const Transform& t);

}  // namespace wsi
