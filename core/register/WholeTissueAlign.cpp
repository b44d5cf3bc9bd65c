// Stage 2b, candidate generator: the rigid search over the full circle of rotations and every
// translation of two images (segmented shapes, or stain amounts), zero outside the tissue.
//
// 1. The moving image is resampled to the fixed one's pixel size; both are cropped to
//    their tissue (non-zero) bounding box.
// 2. Coarse scan: on images scaled to coarseMaxSide (long side of the fixed analysis image), every
//    coarseAngleStepDeg over 360 deg, all translations per angle by FFT (RotationCorrelator).
// 3. The refineCandidates best local minima at least separationDeg apart are refined on the
//    coarse image by bisection (step/2, step/4); the fineCandidates best go on at refineMaxSide,
//    halving the step down to fineAngleStepDeg/2, then a parabola through the last three costs
//    gives the sub-step angle (kept only when it is better).
// 4. confidence = (c_rival - c_best) / c_rival on the coarse scan, with c_rival the lowest cost at
//    least separationDeg away from the best angle: 0 when another orientation fits as well.
// Without the fine stage (the NGF selection refines by itself) the coarse-refined candidates are
// returned, best first.
#include <algorithm>
#include <cmath>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/register/WholeTissue.h"
#include "core/register/WholeTissueCandidates.h"
#include "core/register/WholeTissueSearch.h"

namespace wsi {
namespace {

using Score = RotationCorrelator::Score;
constexpr double kDeg = M_PI / 180.0;

struct Crops {
  cv::Mat fixed, moving;
  Transform movingToCrop;  // moving analysis px -> moving crop px (at the fixed pixel size)
  Transform cropToFixed;   // fixed crop px -> fixed analysis px
};

cv::Rect tissueBox(const cv::Mat& img) {
  cv::Mat nz;
  cv::compare(img, 0, nz, cv::CMP_NE);  // zero is background; values may be negative (texture)
  return cv::boundingRect(nz);
}

Crops makeCrops(const cv::Mat& fixed, double fixedDs, const cv::Mat& moving, double movingDs) {
  Crops c;
  const double s = movingDs / fixedDs;
  cv::Mat m = moving;
  Transform resample = Transform::Identity();
  if (std::abs(s - 1.0) > 1e-6) {
    cv::resize(moving, m, cv::Size(), s, s, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    resample = pixelScale(s);
  }
  const cv::Rect fb = tissueBox(fixed), mb = tissueBox(m);
  c.fixed = fixed(fb).clone();
  c.moving = m(mb).clone();
  c.movingToCrop = translate(-mb.x, -mb.y) * resample;
  c.cropToFixed = translate(fb.x, fb.y);
  return c;
}

struct Scaled {
  RotationCorrelator corr;
  Transform movingIn, fixedOut;  // analysis px -> scaled moving px; scaled fixed px -> analysis px
  Transform toAnalysis(const Score& s) const { return fixedOut * corr.transform(s) * movingIn; }
};

Scaled makeScaled(const Crops& c, double r) {
  cv::Mat f = c.fixed, m = c.moving;
  if (r < 1) {
    cv::resize(c.fixed, f, cv::Size(), r, r, cv::INTER_AREA);
    cv::resize(c.moving, m, cv::Size(), r, r, cv::INTER_AREA);
  }
  const Transform sc = r < 1 ? pixelScale(r) : Transform::Identity();
  return {RotationCorrelator(f, m), sc * c.movingToCrop, c.cropToFixed * sc.inverse()};
}

double angleGap(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 2 * M_PI);
  return std::min(d, 2 * M_PI - d);
}

// Local minima of the circular scan, best first, at least `sep` apart.
std::vector<Score> candidates(const std::vector<Score>& scan, int n, double sep) {
  std::vector<Score> sorted = scan;
  std::sort(sorted.begin(), sorted.end(), [](const Score& a, const Score& b) { return a.cost < b.cost; });
  std::vector<Score> out;
  for (const Score& s : sorted) {
    if (int(out.size()) >= n) break;
    bool far = true;
    for (const Score& o : out) far = far && angleGap(s.angleRad, o.angleRad) >= sep;
    if (far) out.push_back(s);
  }
  return out;
}

// Pattern search around `best`: try +-step, move to the better side and try again (at most a few
// moves per step), else halve the step; stop below minStep. When `finish`, a parabola through the
// last centred triple gives the sub-step angle, kept only when it is better.
Score refine(const RotationCorrelator& corr, Score best, double step, double minStep, bool finish, Progress& progress) {
  double lastStep = 0, costMinus = 0, costPlus = 0;
  int moves = 0;
  while (step >= minStep) {
    progress.check();
    const Score minus = corr.evaluate(best.angleRad - step), plus = corr.evaluate(best.angleRad + step);
    const Score centre = best;
    if (minus.cost < best.cost) best = minus;
    if (plus.cost < best.cost) best = plus;
    if (best.angleRad == centre.angleRad || ++moves > 3) {
      lastStep = best.angleRad == centre.angleRad ? step : 0;
      costMinus = minus.cost, costPlus = plus.cost;
      step /= 2, moves = 0;
    }
  }
  if (finish && lastStep > 0) {
    const double den = costMinus - 2 * best.cost + costPlus;
    if (den > 1e-12) {
      const double off = std::clamp(0.5 * (costMinus - costPlus) / den, -0.5, 0.5) * lastStep;
      progress.check();
      const Score p = corr.evaluate(best.angleRad + off);
      if (p.cost <= best.cost) best = p;
    }
  }
  return best;
}

double confidenceOf(const std::vector<Score>& scan, const Score& best, double sep) {
  double rival = 1.0;
  for (const Score& s : scan)
    if (angleGap(s.angleRad, best.angleRad) >= sep) rival = std::min(rival, s.cost);
  return rival > 0 ? std::clamp((rival - best.cost) / rival, 0.0, 1.0) : 0.0;
}

}  // namespace

RotationSearch searchRotations(const cv::Mat& fixedImage, double fixedDs, const cv::Mat& movingImage, double movingDs,
                               const WholeTissueSearchParams& p, bool fineStage, Progress& progress) {
  RotationSearch out;
  out.candidates.reserve(4);
  if (cv::countNonZero(fixedImage) == 0 || cv::countNonZero(movingImage) == 0) return out;
  const Crops crops = makeCrops(fixedImage, fixedDs, movingImage, movingDs);
  const double longSide = std::max(fixedImage.cols, fixedImage.rows);
  const double sep = std::max(p.separationDeg, 2 * p.coarseAngleStepDeg) * kDeg;

  const Scaled coarse = makeScaled(crops, std::min(1.0, p.coarseMaxSide / longSide));
  const int n = int(std::ceil(360.0 / p.coarseAngleStepDeg - 1e-9));
  std::vector<Score> scan(n);
  // Angles are independent: OpenCV's thread pool shares them out; a cancel skips the rest.
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end && !progress.cancelled(); ++i)
      scan[i] = coarse.corr.evaluate((-180.0 + i * 360.0 / n) * kDeg);
  });
  progress.check();
  const double step = 360.0 / n * kDeg;
  std::vector<Score> cands = candidates(scan, p.refineCandidates, sep);
  for (Score& c : cands) c = refine(coarse.corr, c, step / 2, step / 4, false, progress);
  std::sort(cands.begin(), cands.end(), [](const Score& a, const Score& b) { return a.cost < b.cost; });
  const auto scanBest =
      std::min_element(scan.begin(), scan.end(), [](const Score& a, const Score& b) { return a.cost < b.cost; });
  out.confidence = confidenceOf(scan, *scanBest, sep);
  // Analysis px (moving) -> analysis px (fixed) -> level 0 on both sides (pixel centres).
  auto toLevel0 = [&](const Transform& analysis) {
    return Transform(pixelScale(fixedDs) * analysis * pixelScale(1.0 / movingDs));
  };
  if (!fineStage) {
    for (const Score& c : cands) out.candidates.push_back({toLevel0(coarse.toAnalysis(c)), c.cost, ""});
    return out;
  }
  cands.resize(std::min<size_t>(cands.size(), p.fineCandidates));
  const double rFine = p.refineMaxSide > 0 ? std::min(1.0, p.refineMaxSide / longSide) : 1.0;
  const Scaled fine = makeScaled(crops, rFine);
  Score best;
  for (const Score& c : cands) {
    const Score s =
        refine(fine.corr, fine.corr.evaluate(c.angleRad), step / 8, p.fineAngleStepDeg * kDeg / 2, true, progress);
    if (s.cost < best.cost || best.cost >= 1.0) best = s;
  }
  out.candidates.push_back({toLevel0(fine.toAnalysis(best)), best.cost, ""});
  return out;
}

}  // namespace wsi
