#include "core/register/PoseRefine.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core/optim.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Validate.h"

namespace wsi {

std::vector<std::string> PoseRefineParams::validate() const {
  std::vector<std::string> p;
  check::range(p, "maxSide", maxSide, 64, 4096);
  check::range(p, "levels", levels, 1, 6);
  check::range(p, "sigmaPx", sigmaPx, 0.0, 20.0);
  check::range(p, "eta", eta, 0.001, 10.0);
  check::range(p, "maxIterations", maxIterations, 1, 10000);
  if (samples != 0) check::range(p, "samples", samples, 1000, 100000000);
  check::range(p, "candidates", candidates, 1, 20);
  check::range(p, "maskMarginFraction", maskMarginFraction, 0.0, 0.5);
  return p;
}

PosePyramid makePosePyramid(const cv::Mat& amount, const cv::Mat& mask, double downsample, const PoseRefineParams& p) {
  PosePyramid py;
  const double side = std::max(amount.cols, amount.rows);
  double r = std::min(1.0, p.maxSide / side);
  for (int l = 0; l < p.levels; ++l, r /= 2) {
    cv::Mat img = amount, m = mask;
    if (r < 1) {
      const cv::Size s(std::max(1, int(std::lround(amount.cols * r))), std::max(1, int(std::lround(amount.rows * r))));
      cv::resize(amount, img, s, 0, 0, cv::INTER_AREA);
      cv::resize(mask, m, s, 0, 0, cv::INTER_AREA);
      m = m > 127;
    }
    // A margin of glass around the tissue, so that its outline counts (a round section otherwise
    // looks the same at every rotation once its inner texture is blurred away).
    const int margin = std::max(1, int(std::lround(p.maskMarginFraction * std::max(img.cols, img.rows))));
    cv::dilate(m, m, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin + 1, 2 * margin + 1)));
    py.image.push_back(img);
    py.mask.push_back(m);
    py.downsample.push_back(downsample * double(amount.cols) / double(img.cols));
  }
  return py;
}

PosePairScorer::PosePairScorer(const PosePyramid& fixed, const PosePyramid& moving, const PoseRefineParams& p)
    : m_fixed(fixed), m_moving(moving), m_params(p) {
  const size_t n = std::min(fixed.image.size(), moving.image.size());
  for (size_t l = 0; l < n; ++l)
    m_metrics.push_back(makePoseMetric(p.metric, fixed.image[l], fixed.mask[l], moving.image[l], moving.mask[l],
                                       p.sigmaPx, p.eta, p.samples));
}

Transform PosePairScorer::toLevel(int l, const Transform& t0) const {
  return pixelScale(m_fixed.downsample[size_t(l)]).inverse() * t0 * pixelScale(m_moving.downsample[size_t(l)]);
}

Transform PosePairScorer::toLevel0(int l, const Transform& t) const {
  return pixelScale(m_fixed.downsample[size_t(l)]) * t * pixelScale(m_moving.downsample[size_t(l)]).inverse();
}

double PosePairScorer::score(int level, const Transform& t0) const {
  return m_metrics[size_t(level)]->score(toLevel(level, t0));
}

namespace {

// A perturbation of the pose about the pivot c, in units that move the tissue by about 1 px.
struct Perturbation {
  cv::Point2d c;
  double r = 1;
  PoseModel model = PoseModel::Rigid;
  int dims() const { return model == PoseModel::Rigid ? 3 : 6; }
  Transform operator()(const double* q) const {
    Transform a = Transform::Identity();
    if (model == PoseModel::Rigid) {
      a = rigid(q[0] / r, 0, 0);
      a(0, 2) = q[1], a(1, 2) = q[2];
    } else {
      a(0, 0) += q[0] / r, a(0, 1) += q[1] / r, a(1, 0) += q[2] / r, a(1, 1) += q[3] / r;
      a(0, 2) = q[4], a(1, 2) = q[5];
    }
    return rigid(0, c.x, c.y) * a * rigid(0, -c.x, -c.y);
  }
};

class NegativeScore : public cv::MinProblemSolver::Function {
 public:
  NegativeScore(const PoseMetric& m, const Perturbation& p, const Transform& start, Progress& progress)
      : m_metric(m), m_perturb(p), m_start(start), m_progress(progress) {}
  int getDims() const override { return m_perturb.dims(); }
  double calc(const double* q) const override {
    if (m_progress.cancelled()) return 0;  // the solver ends soon; the caller checks
    return -m_metric.score(m_perturb(q) * m_start);
  }

 private:
  const PoseMetric& m_metric;
  const Perturbation& m_perturb;
  const Transform& m_start;
  Progress& m_progress;
};

Perturbation pivotOf(const cv::Mat& mask, PoseModel model) {
  Perturbation p;
  p.model = model;
  const cv::Moments m = cv::moments(mask, true);
  if (m.m00 <= 0) {
    p.c = {mask.cols / 2.0, mask.rows / 2.0};
    p.r = 0.5 * std::hypot(mask.cols, mask.rows);
    return p;
  }
  p.c = {m.m10 / m.m00, m.m01 / m.m00};
  p.r = std::max(4.0, std::sqrt((m.mu20 + m.mu02) / m.m00));  // RMS radius of the tissue
  return p;
}

}  // namespace

ScoredPose PosePairScorer::refine(int level, const Transform& t0, PoseModel model, Progress& progress) const {
  const PoseMetric& metric = *m_metrics[size_t(level)];
  const Transform start = toLevel(level, t0);
  const Perturbation perturb = pivotOf(m_fixed.mask[size_t(level)], model);
  const cv::Ptr<cv::MinProblemSolver::Function> f(new NegativeScore(metric, perturb, start, progress));
  const double step = level == levels() - 1 ? 3.0 : 1.5;  // px; finer levels start closer
  cv::Mat x = cv::Mat::zeros(1, perturb.dims(), CV_64F), steps(1, perturb.dims(), CV_64F, cv::Scalar(step));
  // The coarsest level may start far off; the finer ones start within a px or two.
  const int iterations = level == levels() - 1 ? m_params.maxIterations : std::max(10, m_params.maxIterations / 3);
  auto solver = cv::DownhillSolver::create(
      f, steps, cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, iterations, 1e-5));
  const double before = metric.score(start);
  const double value = -solver->minimize(x);
  progress.check();
  ScoredPose out;
  if (value > before) {
    out.movingToFixed = toLevel0(level, perturb(x.ptr<double>()) * start);
    out.score = value;
  } else {
    out.movingToFixed = t0;
    out.score = before;
  }
  return out;
}

}  // namespace wsi
