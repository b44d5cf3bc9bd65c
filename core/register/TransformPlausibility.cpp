#include "core/register/TransformPlausibility.h"

#include <cmath>

#include <Eigen/SVD>

#include "core/common/Validate.h"

namespace wsi {
namespace {

// Every writer stores affine matrices; products and inverses keep the last row within rounding.
constexpr double kAffineRowTolerance = 1e-6;

std::string rowText(const Transform& t, int r) {
  return "[" + check::num(t(r, 0)) + ", " + check::num(t(r, 1)) + ", " + check::num(t(r, 2)) + "]";
}

}  // namespace

std::string transformProblem(const Transform& t, double slideExtentPx) {
  if (!t.allFinite()) return "holds a non-finite number";
  if (std::abs(t(2, 0)) > kAffineRowTolerance || std::abs(t(2, 1)) > kAffineRowTolerance ||
      std::abs(t(2, 2) - 1) > kAffineRowTolerance)
    return "not an affine matrix: the last row must be [0, 0, 1], got " + rowText(t, 2);
  const Eigen::Matrix2d linear = t.topLeftCorner<2, 2>();
  const std::string range = " outside [" + check::num(kMinPlausibleScale) + ", " + check::num(kMaxPlausibleScale) + "]";
  // An entry beyond the bound already puts the largest singular value beyond it (and keeps the
  // SVD below from overflowing on entries like 1e300).
  const double largest = linear.cwiseAbs().maxCoeff();
  if (largest > kMaxPlausibleScale) return "scale " + check::num(largest) + range;
  const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(linear).singularValues();  // descending
  if (s(1) <= 1e-12 * std::max(1.0, s(0)))
    return "singular matrix (determinant " + check::num(linear.determinant()) + ")";
  if (s(1) < kMinPlausibleScale) return "scale " + check::num(s(1)) + range;
  if (s(0) > kMaxPlausibleScale) return "scale " + check::num(s(0)) + range;
  const double shift = t.topRightCorner<2, 1>().cwiseAbs().maxCoeff();
  const double maxShift = kMaxShiftInSlides * slideExtentPx;
  if (shift > maxShift)
    return "translation " + check::num(shift) + " px beyond " + check::num(kMaxShiftInSlides) + " x the slide (" +
           check::num(maxShift) + " px)";
  return {};
}

}  // namespace wsi
