#include "core/register/FineMI.h"

#include <chrono>
#include <cmath>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/register/FineMIMetric.h"

namespace wsi {

using fine::AffineFrame;
using fine::MattesMI;
using fine::MiLevel;
using fine::Rng;
using fine::Sample;
using fine::Vec6;

std::vector<std::string> FineParams::validate() const {
  std::vector<std::string> p;
  check::atLeast(p, "samples", samples, 100);
  check::atLeast(p, "iterations", iterations, 1);
  check::above(p, "maxStepLength", maxStepLength, 0.0);
  check::range(p, "histogramBins", histogramBins, 8, 256);
  check::range(p, "pyramidLevels", pyramidLevels, 1, 5);
  check::atLeast(p, "stepA", stepA, 0.0);
  check::range(p, "stepAlpha", stepAlpha, 0.0, 2.0, check::Ends::OpenLow);
  check::atLeast(p, "guardSamples", guardSamples, 1000);
  if (maxSidePx != 0) check::atLeast(p, "maxSidePx", maxSidePx, 64);
  check::range(p, "stainGateTolerance", stainGateTolerance, 0.0, 1.0);
  check::range(p, "stainGateMinSimilarity", stainGateMinSimilarity, 0.0, 10.0);
  return p;
}

namespace {

constexpr int kCalibrationMeasurements = 5;
constexpr double kRequiredValidRatio = 0.25;  // as elastix's RequiredRatioOfValidSamples
constexpr int kCheckEvery = 100;

void checkInput(const FineInput& in) {
  const auto okType = [](const cv::Mat& m) { return m.type() == CV_8UC1 || m.type() == CV_32FC1; };
  if (in.fixedGrey.empty() || in.movingGrey.empty()) throw UsageError("fine registration", "empty ROI image");
  if (!okType(in.fixedGrey) || !okType(in.movingGrey))
    throw UsageError("fine registration", "ROI images must be single-channel CV_8U or CV_32F luminance");
  if (in.fixedGrey.size() != in.movingGrey.size())
    throw UsageError("fine registration", "fixed and moving ROIs differ in size");
  if (!in.fixedMask.empty() && (in.fixedMask.type() != CV_8UC1 || in.fixedMask.size() != in.fixedGrey.size()))
    throw UsageError("fine registration", "the fixed mask must be CV_8U of the ROI's size");
  if (in.fixedGrey.cols < 16 || in.fixedGrey.rows < 16)
    throw UsageError("fine registration", "ROI smaller than 16x16 px");
  if (in.fixedGrey.cols > 65535 || in.fixedGrey.rows > 65535)
    throw UsageError("fine registration", "ROI larger than 65535 px on a side");
}

// Level 0 gets elastix's finest-level smoothing (sigma 0.5 px); each coarser level is a pyrDown.
std::vector<MiLevel> buildPyramid(const FineInput& in, int levels) {
  cv::Mat fixed, moving, mask = in.fixedMask;
  in.fixedGrey.convertTo(fixed, CV_32F);
  in.movingGrey.convertTo(moving, CV_32F);
  cv::GaussianBlur(fixed, fixed, cv::Size(3, 3), 0.5);
  cv::GaussianBlur(moving, moving, cv::Size(3, 3), 0.5);
  std::vector<MiLevel> pyramid;
  pyramid.push_back(fine::makeLevel(fixed, moving, mask, 1.0));
  for (int l = 1; l < levels && std::min(fixed.cols, fixed.rows) >= 64; ++l) {
    cv::pyrDown(fixed, fixed);
    cv::pyrDown(moving, moving);
    if (!mask.empty()) cv::resize(mask, mask, fixed.size(), 0, 0, cv::INTER_NEAREST);
    pyramid.push_back(fine::makeLevel(fixed, moving, mask, std::ldexp(1.0, l)));
  }
  return pyramid;
}

struct LevelRun {
  int iterations = 0;
  bool ok = true;
  std::string message;
};

// Gain a such that the mean first step moves the ROI by maxStepLength (elastix ASGD's automatic
// parameter estimation, simplified: gradient magnitudes measured on a few independent sample sets).
double calibrateGain(MattesMI& metric, const Vec6& p, const AffineFrame& frame, const FineParams& params, Rng& rng,
                     std::vector<Sample>& samples) {
  double sum = 0;
  for (int i = 0; i < kCalibrationMeasurements; ++i) {
    metric.draw(params.samples, rng, samples);
    sum += frame.maxDisplacement(metric.evaluate(samples, p, frame, true).gradient);
  }
  const double mean = sum / kCalibrationMeasurements;
  if (!(mean > 0) || !std::isfinite(mean)) return 0;
  return params.maxStepLength * std::pow(params.stepA + 1, params.stepAlpha) / mean;
}

// Stochastic gradient ascent of MI with gain a/(A + k + 1)^alpha, new samples every iteration, and
// every step's displacement bounded by maxStepLength * ((A + 1)/(A + k + 1))^alpha <= maxStepLength.
LevelRun optimiseLevel(const MiLevel& level, const FineParams& params, const AffineFrame& frame, Vec6& p, Rng& rng,
                       Progress& progress, int levelIndex) {
  LevelRun run;
  MattesMI metric(level, params.histogramBins);
  std::vector<Sample> samples;
  const double a = calibrateGain(metric, p, frame, params, rng, samples);
  if (a <= 0) return {0, false, "no MI gradient at level " + std::to_string(levelIndex)};
  const int minValid = static_cast<int>(kRequiredValidRatio * params.samples);
  for (int k = 0; k < params.iterations; ++k) {
    if (k % kCheckEvery == 0)
      progress.report(ProgressStage::FineRegistration, k, params.iterations, "level " + std::to_string(levelIndex));
    metric.draw(params.samples, rng, samples);
    const fine::MiValue v = metric.evaluate(samples, p, frame, true);
    if (v.valid < minValid) return {k, false, "too many samples map outside the moving ROI"};
    const double decay = std::pow((params.stepA + 1) / (params.stepA + k + 1), params.stepAlpha);
    Vec6 step = a * decay / std::pow(params.stepA + 1, params.stepAlpha) * v.gradient;
    // The bound decays with the gain: the MI gradient is often steeper near the optimum than where
    // the gain was calibrated, and a fixed bound would then keep every late step at full length.
    const double bound = params.maxStepLength * decay, d = frame.maxDisplacement(step);
    if (d > bound) step *= bound / d;
    if (!step.allFinite()) return {k, false, "non-finite step"};
    p += step;
    run.iterations = k + 1;
  }
  return run;
}

AffineFrame frameOf(const cv::Size& size) {
  AffineFrame f;
  f.width = size.width;
  f.height = size.height;
  f.cx = 0.5 * (size.width - 1);
  f.cy = 0.5 * (size.height - 1);
  f.r = std::sqrt((f.width * f.width + f.height * f.height) / 12.0);  // RMS distance from the centre
  return f;
}

bool flat(const MiLevel& level) { return !(level.fixedMax > level.fixedMin) || !(level.movingMax > level.movingMin); }

FineResult fallback(FineResult r, std::string message) {
  r.movingToFixed = Transform::Identity();
  r.status = StageStatus::Fallback;
  r.message = std::move(message);
  return r;
}

}  // namespace

FineResult registerFineMI(const FineInput& input, const FineParams& params, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const auto finish = [&](FineResult r) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  FineResult result;
  if (const auto problems = params.validate(); !problems.empty())
    throw UsageError("fine registration", "invalid parameters: " + problems.front());
  if (!params.enabled) return finish(result);
  checkInput(input);
  const std::vector<MiLevel> pyramid = buildPyramid(input, params.pyramidLevels);
  if (flat(pyramid[0])) return finish(fallback(result, "flat ROI image: no information to register"));
  if (pyramid[0].empty()) return finish(fallback(result, "empty fixed mask"));
  const AffineFrame frame = frameOf(input.fixedGrey.size());
  Vec6 p = Vec6::Zero();
  Rng rng(params.seed);
  for (int l = static_cast<int>(pyramid.size()) - 1; l >= 0; --l) {
    if (pyramid[static_cast<std::size_t>(l)].empty() || flat(pyramid[static_cast<std::size_t>(l)])) continue;
    const LevelRun run = optimiseLevel(pyramid[static_cast<std::size_t>(l)], params, frame, p, rng, progress, l);
    result.iterations += run.iterations;
    if (!run.ok) return finish(fallback(result, run.message));
  }
  // Guard: compare MI at identity and at the result on one fixed, large sample at full resolution.
  MattesMI guard(pyramid[0], params.histogramBins);
  Rng guardRng(static_cast<std::uint64_t>(params.seed) ^ 0x5DEECE66Dull);
  std::vector<Sample> guardSamples;
  guard.draw(params.guardSamples, guardRng, guardSamples);
  result.miBefore = guard.evaluate(guardSamples, Vec6::Zero(), frame, false).mi;
  result.miAfter = guard.evaluate(guardSamples, p, frame, false).mi;
  const Transform fixedToMoving = frame.fixedToMoving(p);
  if (fixedToMoving.allFinite()) result.optimum = fixedToMoving.inverse();
  result.noGain = !(result.miAfter >= result.miBefore);
  if (result.noGain || !fixedToMoving.allFinite())
    return finish(fallback(result, "MI did not improve on the incoming estimate (optimum within " +
                                       std::to_string(frame.maxDisplacement(p)) + " px of it)"));
  result.movingToFixed = fixedToMoving.inverse();
  result.status = StageStatus::Ok;
  return finish(result);
}

}  // namespace wsi
