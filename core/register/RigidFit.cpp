#include "core/register/RigidFit.h"

// GCC 12 at -O3 reports a false -Wstringop-overread inside Eigen's vectorised umeyama.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace wsi {

std::optional<Transform> fitRigid(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
                                  bool withScale) {
  const int n = int(from.size());
  if (n < 2 || int(to.size()) != n) return std::nullopt;
  Eigen::Matrix2Xd a(2, n), b(2, n);
  for (int i = 0; i < n; ++i) {
    a.col(i) << from[i].x, from[i].y;
    b.col(i) << to[i].x, to[i].y;
  }
  // Degenerate configurations: a spread below one pixel, or (for 3+ points) collinear points.
  const Eigen::Vector2d mean = a.rowwise().mean();
  const Eigen::Matrix2d cov = (a.colwise() - mean) * (a.colwise() - mean).transpose() / n;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  if (es.eigenvalues()(1) < 1.0) return std::nullopt;
  if (n >= 3 && es.eigenvalues()(0) < 1e-3 * es.eigenvalues()(1)) return std::nullopt;
  const Eigen::Matrix3d t = Eigen::umeyama(a, b, withScale);
  if (!t.allFinite()) return std::nullopt;
  return Transform(t);
}

std::vector<std::array<int, 3>> allTriples(int n) {
  std::vector<std::array<int, 3>> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) out.push_back({i, j, k});
  return out;
}

}  // namespace wsi
