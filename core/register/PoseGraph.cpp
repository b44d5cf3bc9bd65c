#include "core/register/PoseGraph.h"

#include <cmath>

#include <Eigen/Dense>

namespace wsi {
namespace {

constexpr double kPrior = 1e-6;

// Each unknown slice i is a similarity (Rigid: made rigid at the end) or an affine map, written about
// its own anchor o_i (where the ROI centre lies in slice i by the initial placement):
//   similarity X_i(o_i + d) = s_i + [a −b; b a] d, parameters (a, b, s);
//   affine     X_i(o_i + d) = s_i + A_i d,        parameters (A00, A01, A10, A11, s).
// Anchored so, the parameters are of one size (d is at most a box, s a position) and the normal
// equations stay well conditioned whatever the slide size. Both are linear in their parameters.
struct Anchored {
  std::vector<int> column;         // slice -> first of its columns, -1 when fixed
  std::vector<Eigen::Vector2d> o;  // anchor per slice (slice level-0 px)
};

int parameterCount(PoseModel m) { return m == PoseModel::Affine ? 6 : 4; }

// Row coefficients of X_i applied to slice point o_i + d: value = c · θ_i, for x and y.
void coefficients(PoseModel m, const Eigen::Vector2d& d, Eigen::VectorXd& cx, Eigen::VectorXd& cy) {
  if (m == PoseModel::Affine) {
    cx.resize(6), cy.resize(6);
    cx << d.x(), d.y(), 0, 0, 1, 0;
    cy << 0, 0, d.x(), d.y(), 0, 1;
  } else {
    cx.resize(4), cy.resize(4);
    cx << d.x(), -d.y(), 1, 0;
    cy << d.y(), d.x(), 0, 1;
  }
}

Eigen::VectorXd paramsOf(PoseModel m, const Transform& t, const Eigen::Vector2d& o) {
  const Eigen::Vector2d s = apply(t, o);
  Eigen::VectorXd th(parameterCount(m));
  if (m == PoseModel::Affine) th << t(0, 0), t(0, 1), t(1, 0), t(1, 1), s.x(), s.y();
  // The similarity closest to t's linear part: a = (m00 + m11)/2, b = (m10 − m01)/2.
  else th << (t(0, 0) + t(1, 1)) / 2, (t(1, 0) - t(0, 1)) / 2, s.x(), s.y();
  return th;
}

// The map θ about its anchor o (a similarity or an affine map, as solved).
Transform transformOf(PoseModel m, const Eigen::VectorXd& th, const Eigen::Vector2d& o) {
  Transform t = Transform::Identity();
  if (m == PoseModel::Affine) t(0, 0) = th(0), t(0, 1) = th(1), t(1, 0) = th(2), t(1, 1) = th(3);
  else t(0, 0) = th(0), t(0, 1) = -th(1), t(1, 0) = th(1), t(1, 1) = th(0);
  t.col(2).head<2>() = th.tail<2>() - t.topLeftCorner<2, 2>() * o;
  return t;
}

// The result: the affine map as solved; for Rigid, the rigid transform with the rotation of θ that
// puts o where θ puts it.
Transform resultOf(PoseModel m, const Eigen::VectorXd& th, const Eigen::Vector2d& o) {
  if (m == PoseModel::Affine) return transformOf(m, th, o);
  const double n = std::hypot(th(0), th(1));
  Eigen::VectorXd unit(4);
  unit << (n > 0 ? th(0) / n : 1), (n > 0 ? th(1) / n : 0), th(2), th(3);
  return transformOf(m, unit, o);
}

}  // namespace

PoseGraphResult solvePoseGraph(const std::vector<Transform>& initial, int reference, const std::vector<PoseEdge>& edges,
                               const std::vector<cv::Point2d>& points, double scalePx, int iterations,
                               PoseModel model) {
  const int n = int(initial.size());
  const int K = parameterCount(model);
  PoseGraphResult out;
  out.toRef = initial;
  out.edgeResidual.assign(edges.size(), 0.0);
  out.edgeWeight.assign(edges.size(), 0.0);
  if (edges.empty() || points.empty() || n == 0) return out;

  Eigen::Vector2d centre(0, 0);
  for (const auto& p : points) centre += Eigen::Vector2d(p.x, p.y);
  centre /= double(points.size());
  Anchored a;
  a.column.assign(n, -1);
  a.o.resize(n);
  int unknowns = 0;
  for (const auto& e : edges)
    for (int s : {e.fixed, e.moving})
      if (s != reference && a.column[s] < 0) a.column[s] = K * unknowns++;
  for (int i = 0; i < n; ++i) a.o[i] = apply(Transform(initial[i].inverse()), centre);
  std::vector<Eigen::VectorXd> theta(n);
  for (int i = 0; i < n; ++i) theta[i] = paramsOf(model, initial[i], a.o[i]);
  const std::vector<Eigen::VectorXd> theta0 = theta;
  if (unknowns == 0) return out;

  // The points of each edge in its moving slice, and where the edge puts them in the fixed slice.
  std::vector<std::vector<Eigen::Vector2d>> pm(edges.size()), pf(edges.size());
  for (size_t k = 0; k < edges.size(); ++k) {
    const Transform back = initial[edges[k].moving].inverse();
    for (const auto& q : points) {
      const Eigen::Vector2d p = apply(back, Eigen::Vector2d(q.x, q.y));
      pm[k].push_back(p);
      pf[k].push_back(apply(edges[k].movingToFixed, p));
    }
  }
  auto residualOf = [&](size_t k, const std::vector<Transform>& x) {
    double sum = 0;
    for (size_t j = 0; j < pm[k].size(); ++j)
      sum += (apply(x[edges[k].moving], pm[k][j]) - apply(x[edges[k].fixed], pf[k][j])).squaredNorm();
    return std::sqrt(sum / double(pm[k].size()));
  };

  std::vector<double> w(edges.size());
  for (size_t k = 0; k < edges.size(); ++k) w[k] = edges[k].weight;
  for (int it = 0; it < std::max(1, iterations); ++it) {
    Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(K * unknowns, K * unknowns);
    Eigen::VectorXd atb = Eigen::VectorXd::Zero(K * unknowns);
    for (size_t k = 0; k < edges.size(); ++k) {
      const int m = edges[k].moving, f = edges[k].fixed;
      const int cmCol = a.column[m], cfCol = a.column[f];
      for (size_t j = 0; j < pm[k].size(); ++j) {
        Eigen::VectorXd mx, my, fx, fy;
        coefficients(model, pm[k][j] - a.o[m], mx, my);
        coefficients(model, pf[k][j] - a.o[f], fx, fy);
        // Residual X_m(p) − X_f(R p) = 0, one row for x and one for y. A row touches at most the two
        // slices' K columns each: its normal-equation terms are added block by block.
        for (int axis = 0; axis < 2; ++axis) {
          const Eigen::VectorXd cm = axis == 0 ? mx : my, cf = -(axis == 0 ? fx : fy);
          double rhs = 0;
          if (cmCol < 0) rhs -= cm.dot(theta[m]);
          if (cfCol < 0) rhs -= cf.dot(theta[f]);
          for (const auto& [col, c] : {std::pair{cmCol, cm}, std::pair{cfCol, cf}}) {
            if (col < 0) continue;
            atb.segment(col, K) += w[k] * rhs * c;
            if (cmCol >= 0) ata.block(col, cmCol, K, K) += w[k] * c * cm.transpose();
            if (cfCol >= 0) ata.block(col, cfCol, K, K) += w[k] * c * cf.transpose();
          }
        }
      }
    }
    // A faint pull towards the chain's placement keeps a slice solvable that only a down-weighted
    // edge reaches; against the data's terms (at least 1 per point) it moves nothing measurable.
    for (int i = 0; i < n; ++i)
      if (a.column[i] >= 0)
        for (int c = 0; c < K; ++c)
          ata(a.column[i] + c, a.column[i] + c) += kPrior, atb(a.column[i] + c) += kPrior * theta0[i](c);
    const Eigen::VectorXd x = ata.ldlt().solve(atb);
    if (!x.allFinite()) break;  // a disconnected part: keep the last good placements
    for (int i = 0; i < n; ++i)
      if (a.column[i] >= 0) theta[i] = x.segment(a.column[i], K);
    std::vector<Transform> solved(n);
    for (int i = 0; i < n; ++i) solved[i] = transformOf(model, theta[i], a.o[i]);
    for (size_t k = 0; k < edges.size(); ++k) {
      const double r = residualOf(k, solved);
      w[k] = edges[k].weight / (1 + (r / scalePx) * (r / scalePx));
    }
  }
  for (int i = 0; i < n; ++i)
    if (a.column[i] >= 0) out.toRef[i] = resultOf(model, theta[i], a.o[i]);
  for (size_t k = 0; k < edges.size(); ++k) {
    out.edgeResidual[k] = residualOf(k, out.toRef);
    out.edgeWeight[k] = w[k];
  }
  return out;
}

}  // namespace wsi
