#include "core/field/MergedField.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/io/SlideFactory.h"

namespace wsi {
namespace {

Eigen::Vector2d clampToBox(const Eigen::Vector2d& p, const cv::Rect2d& b) {
  return {std::clamp(p.x(), b.x, b.x + b.width), std::clamp(p.y(), b.y, b.y + b.height)};
}

Eigen::Matrix2d linearPart(const Transform& t) { return t.topLeftCorner<2, 2>(); }

double det2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string fmt(double v, int decimals) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::vector<std::string> FieldParams::validate() const {
  std::vector<std::string> p;
  check::atLeast(p, "reachPx", reachPx, 0.0);
  check::range(p, "reachFraction", reachFraction, 0.0, 10.0, check::Ends::OpenLow);
  check::range(p, "edgePx", edgePx, 1.0, 4096.0);
  check::range(p, "gridStepPx", gridStepPx, 4.0, 4096.0);
  check::range(p, "minConfidence", minConfidence, 0.0, 1.0);
  check::range(p, "minJacobian", minJacobian, 0.0, 1.0, check::Ends::Open);
  return p;
}

SectionField::SectionField(const Transform& wholeToRef, std::vector<FieldPull> pulls, const cv::Rect2d& frame0,
                           const FieldParams& params)
    : m_whole(wholeToRef), m_wholeInv(wholeToRef.inverse()), m_pulls(std::move(pulls)), m_frame(frame0),
      m_step(params.gridStepPx) {
  check::throwIfInvalid(params.validate(), "field parameters");
  m_reach = params.reachPx > 0 ? params.reachPx : params.reachFraction * std::hypot(frame0.width, frame0.height);
  m_reach = std::max(m_reach, 1.0);
  m_edge = std::min(params.edgePx, m_reach / 16);  // keeps the whole-tissue share at a box edge ≤ 1/257
  const double widest = m_reach / 16;
  for (;;) {
    m_pullInv.clear();
    for (const FieldPull& p : m_pulls) m_pullInv.push_back(p.toRef.inverse());
    sample();
    Eigen::Vector2d where;
    m_minJacobian = jacobianCheck(&where);
    if (m_minJacobian >= params.minJacobian || m_pulls.empty()) break;
    const std::string at =
        " (Jacobian " + fmt(m_minJacobian, 3) + " at " + fmt(where.x(), 0) + "," + fmt(where.y(), 0) + ")";
    // Relax: first hand over between boxes more gently, then let go of a pull.
    if (m_edge < widest) {
      m_edge = std::min(2 * m_edge, widest);
      m_notes.push_back("edge width raised to " + fmt(m_edge, 0) + " px: the ROIs' transforms disagree nearby" + at);
      continue;
    }
    // Of the two pulls nearest the worst cell, the less confident one lets go of this section.
    std::vector<size_t> order(m_pulls.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto dist = [&](size_t k) { return (clampToBox(where, m_pulls[k].box0) - where).norm(); };
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dist(a) < dist(b); });
    size_t drop = order[0];
    if (order.size() > 1 && m_pulls[order[1]].confidence < m_pulls[order[0]].confidence) drop = order[1];
    m_notes.push_back("ROI " + m_pulls[drop].roi + " let go: with it the field folds" + at);
    m_pulls.erase(m_pulls.begin() + std::ptrdiff_t(drop));
  }
}

// One weight per box from where y lies: inside, (δ + ρ)² with δ the distance to the nearest edge;
// outside, at distance d, ρ⁴ / (ρ² + d²/c) with c the ROI's confidence; against ρ⁴ / reach² for the
// whole-tissue transform. Continuous everywhere; over its box the ROI's transform all but exact
// whatever its confidence (the whole-tissue share at its edge is ρ²/(reach² + ρ²)); outside, its pull
// halves at reach·√c; where boxes overlap the deeper one counts more. Written by hand: no library
// here blends affine maps like this (docs/merged-field.md).
Eigen::Vector2d SectionField::exactResidual(const Eigen::Vector2d& y) const {
  const double rho = m_edge, rho2 = rho * rho;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = rho2 * rho2 / (m_reach * m_reach);
  for (size_t k = 0; k < m_pulls.size(); ++k) {
    const cv::Rect2d& b = m_pulls[k].box0;
    const Eigen::Vector2d p = clampToBox(y, b);
    const double d2 = (p - y).squaredNorm();
    double w = 0;
    if (d2 > 0) {
      w = rho2 * rho2 / (rho2 + d2 / std::max(m_pulls[k].confidence, 1e-3));
    } else {
      const double depth = std::min({y.x() - b.x, b.x + b.width - y.x(), y.y() - b.y, b.y + b.height - y.y()});
      w = (depth + rho) * (depth + rho);
    }
    sum += w * (apply(m_pullInv[k], p) - apply(m_wholeInv, p));
    weight += w;
  }
  return sum / weight;
}

namespace {

// Every `step` px over [lo, lo + size], plus `extra` inside it, sorted, without duplicates.
std::vector<double> nodeLine(double lo, double size, double step, std::vector<double> extra) {
  std::vector<double> v;
  const int n = int(std::ceil(size / step));
  for (int k = 0; k <= n; ++k) v.push_back(lo + k * step);
  for (double e : extra)
    if (e > lo && e < lo + n * step) v.push_back(e);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return b - a < 1e-6; }), v.end());
  return v;
}

// The cell [v[i], v[i+1]] holding t (clamped to the line) and t's fraction across it.
std::pair<int, double> cellOf(const std::vector<double>& v, double t) {
  const int last = int(v.size()) - 2;
  int i = int(std::upper_bound(v.begin(), v.end(), t) - v.begin()) - 1;
  i = std::clamp(i, 0, last);
  return {i, std::clamp((t - v[size_t(i)]) / (v[size_t(i) + 1] - v[size_t(i)]), 0.0, 1.0)};
}

}  // namespace

void SectionField::sample() {
  m_residual.release();
  m_xs.clear();
  m_ys.clear();
  if (m_pulls.empty() || m_frame.width <= 0 || m_frame.height <= 0) return;
  std::vector<double> ex, ey;
  for (const FieldPull& p : m_pulls) {
    ex.insert(ex.end(), {p.box0.x, p.box0.x + p.box0.width});
    ey.insert(ey.end(), {p.box0.y, p.box0.y + p.box0.height});
  }
  m_xs = nodeLine(m_frame.x, m_frame.width, m_step, ex);
  m_ys = nodeLine(m_frame.y, m_frame.height, m_step, ey);
  const int nx = int(m_xs.size()), ny = int(m_ys.size());
  m_residual.create(ny, nx, CV_32FC2);
  cv::parallel_for_(cv::Range(0, ny), [&](const cv::Range& rows) {
    for (int j = rows.start; j < rows.end; ++j) {
      auto* row = m_residual.ptr<cv::Vec2f>(j);
      for (int i = 0; i < nx; ++i) {
        const Eigen::Vector2d d = exactResidual({m_xs[size_t(i)], m_ys[size_t(j)]});
        row[i] = cv::Vec2f(float(d.x()), float(d.y()));
      }
    }
  });
}

double SectionField::jacobianCheck(Eigen::Vector2d* where) const {
  const Eigen::Matrix2d L = linearPart(m_wholeInv);
  const double wholeDet = L.determinant();
  if (m_residual.empty()) {
    if (where) *where = {m_frame.x + m_frame.width / 2, m_frame.y + m_frame.height / 2};
    return wholeDet;
  }
  double worst = std::numeric_limits<double>::infinity();
  Eigen::Vector2d at(0, 0);
  const auto node = [&](int i, int j) {
    const cv::Vec2f v = m_residual.at<cv::Vec2f>(j, i);
    return Eigen::Vector2d(v[0], v[1]);
  };
  // A bilinear cell keeps a positive determinant inside when it has one at its four corners.
  for (int j = 0; j + 1 < m_residual.rows; ++j)
    for (int i = 0; i + 1 < m_residual.cols; ++i) {
      const double hx = m_xs[size_t(i) + 1] - m_xs[size_t(i)], hy = m_ys[size_t(j) + 1] - m_ys[size_t(j)];
      const Eigen::Vector2d d00 = node(i, j), d10 = node(i + 1, j), d01 = node(i, j + 1), d11 = node(i + 1, j + 1);
      const Eigen::Vector2d bottom = L.col(0) + (d10 - d00) / hx, top = L.col(0) + (d11 - d01) / hx,
                            left = L.col(1) + (d01 - d00) / hy, right = L.col(1) + (d11 - d10) / hy;
      const double d = std::min({det2(bottom, left), det2(bottom, right), det2(top, left), det2(top, right)});
      if (d < worst) worst = d, at = {m_xs[size_t(i)] + hx / 2, m_ys[size_t(j)] + hy / 2};
    }
  if (where) *where = at;
  return std::min(worst, wholeDet);
}

Eigen::Vector2d SectionField::gridResidual(const Eigen::Vector2d& y) const {
  if (m_residual.empty()) return Eigen::Vector2d::Zero();
  const auto [i, a] = cellOf(m_xs, y.x());
  const auto [j, b] = cellOf(m_ys, y.y());
  const auto at = [&](int ii, int jj) {
    const cv::Vec2f n = m_residual.at<cv::Vec2f>(jj, ii);
    return Eigen::Vector2d(n[0], n[1]);
  };
  return (1 - a) * (1 - b) * at(i, j) + a * (1 - b) * at(i + 1, j) + (1 - a) * b * at(i, j + 1) +
         a * b * at(i + 1, j + 1);
}

Eigen::Vector2d SectionField::toSection(const Eigen::Vector2d& y) const {
  return apply(m_wholeInv, y) + gridResidual(y);
}

Eigen::Vector2d SectionField::toReference(const Eigen::Vector2d& x, bool* converged) const {
  Eigen::Vector2d y = apply(m_whole, x);
  const Eigen::Matrix2d L = linearPart(m_wholeInv);
  const double h = std::max(0.25, m_step / 64);
  for (int it = 0; it < 60; ++it) {
    const Eigen::Vector2d f = toSection(y) - x;
    if (f.norm() < 1e-3) {
      if (converged) *converged = true;
      return y;
    }
    // Jacobian of the backward map: the whole-tissue part exactly, the residual's by central differences.
    Eigen::Matrix2d J = L;
    J.col(0) += (gridResidual(y + Eigen::Vector2d(h, 0)) - gridResidual(y - Eigen::Vector2d(h, 0))) / (2 * h);
    J.col(1) += (gridResidual(y + Eigen::Vector2d(0, h)) - gridResidual(y - Eigen::Vector2d(0, h))) / (2 * h);
    if (std::abs(J.determinant()) < 1e-9) break;
    y -= J.inverse() * f;
  }
  if (converged) *converged = (toSection(y) - x).norm() < 1e-2;
  return y;
}

cv::Size referenceSize(const StackTransforms& t) {
  const size_t ref = size_t(t.reference);
  if (ref < t.sizes0.size() && t.sizes0[ref].area() > 0) return t.sizes0[ref];
  return openSlide(t.files.at(ref))->levelSize(0);
}

SectionField mergedField(const StackTransforms& t, int slice, cv::Size refSize0, const FieldParams& params,
                         const std::vector<std::string>& leaveOut) {
  const cv::Rect2d frame(0, 0, refSize0.width, refSize0.height);
  std::vector<FieldPull> pulls;
  const size_t i = size_t(slice);
  if (slice != t.reference)
    for (size_t r = 0; r < t.rois.size(); ++r) {
      if (std::find(leaveOut.begin(), leaveOut.end(), t.rois[r].name) != leaveOut.end()) continue;
      const bool ok = t.roiOk.empty() || t.roiOk[r][i];
      const double conf = t.roiConfidence.empty() ? 1.0 : t.roiConfidence[r][i];
      if (!ok || conf < params.minConfidence) continue;
      pulls.push_back({t.rois[r].name, cv::Rect2d(t.rois[r].box0), t.finalToRef[r][i], conf});
    }
  return SectionField(t.wholeToRef.at(i), std::move(pulls), frame, params);
}

std::vector<SectionField> mergedFields(const StackTransforms& t, cv::Size refSize0, const FieldParams& params,
                                       const std::vector<std::string>& leaveOut) {
  for (const std::string& name : leaveOut)
    if (std::none_of(t.rois.begin(), t.rois.end(), [&](const RoiSpec& r) { return r.name == name; }))
      throw UsageError("--leave-out", "no ROI named '" + name + "'");
  std::vector<SectionField> out;
  for (size_t i = 0; i < t.files.size(); ++i) out.push_back(mergedField(t, int(i), refSize0, params, leaveOut));
  return out;
}

}  // namespace wsi
