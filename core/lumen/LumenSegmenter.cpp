#include "core/lumen/LumenSegmenter.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/io/SlideFactory.h"
#include "core/lumen/LumenRegion.h"
#include "core/lumen/LumenShape.h"
#include "core/register/WarpedRegion.h"

namespace wsi {

std::vector<std::string> LumenParams::validate() const {
  std::vector<std::string> p;
  check::range(p, "scoreSigmaPx", scoreSigmaPx, 0.3, 50.0);
  check::range(p, "textureWeight", textureWeight, 0.0, 10.0);
  check::range(p, "thresholdSteps", thresholdSteps, 2, 1000);
  check::range(p, "wallGapPx", wallGapPx, 0, 50);
  check::range(p, "minContrast", minContrast, 0.0, 5.0);
  check::range(p, "edgeReachPx", edgeReachPx, 0, 50);
  check::range(p, "closeRadiusPx", closeRadiusPx, 0, 50);
  check::range(p, "smoothRadiusPx", smoothRadiusPx, 0, 50);
  check::range(p, "minAreaFraction", minAreaFraction, 0.0, 1.0);
  check::range(p, "maxAreaFraction", maxAreaFraction, 0.0, 1.0);
  if (minAreaFraction >= maxAreaFraction) p.push_back("minAreaFraction: must be below maxAreaFraction");
  check::range(p, "maxSeedDistanceFraction", maxSeedDistanceFraction, 0.0, 2.0);
  check::range(p, "minOverlap", minOverlap, 0.0, 1.0);
  check::range(p, "maxAreaRatio", maxAreaRatio, 1.0, 100.0);
  check::range(p, "maxBorderFraction", maxBorderFraction, 0.0, 1.0);
  check::range(p, "minSolidity", minSolidity, 0.0, 1.0);
  check::range(p, "maxContrastDrop", maxContrastDrop, 1.0, 100.0);
  check::range(p, "weakWallAreaRatio", weakWallAreaRatio, 1.0, 100.0);
  return p;
}

namespace {

struct Context {
  cv::Mat score, gradient;
  cv::Point2d seed;
  cv::Mat prior;  // the neighbour's lumen, may be empty
  double priorArea = 0;
  const LumenParams& p;
};

// Mean score in a ring just outside `mask` minus the mean inside.
double ringContrast(const cv::Mat& score, const cv::Mat& mask) {
  cv::Mat ring;
  cv::dilate(mask, ring, disk(3));
  ring &= ~mask;
  if (cv::countNonZero(ring) == 0) return 0;
  return cv::mean(score, ring)[0] - cv::mean(score, mask)[0];
}

struct Candidate {
  cv::Mat mask;
  std::string how;
  double threshold = 0, contrast = 0;
  MaskShape shape;
};

// The region {score < t} with thin channels cut, the component at the prior / the seed with its
// holes filled (core/lumen/LumenRegion.h), then what the cut took off it given back.
std::optional<Candidate> candidateAt(const Context& c, double t) {
  const cv::Mat region = c.score < t;
  cv::Mat opened = region;
  if (c.p.wallGapPx > 0) cv::morphologyEx(region, opened, cv::MORPH_OPEN, disk(c.p.wallGapPx));
  const double roiArea = double(region.total());
  const RegionRules rules{c.seed,
                          c.prior,
                          c.priorArea,
                          c.p.minAreaFraction * roiArea,
                          c.p.maxAreaFraction * roiArea,
                          c.p.maxSeedDistanceFraction * std::max(region.cols, region.rows),
                          c.p.minOverlap,
                          c.p.maxAreaRatio};
  std::optional<LumenRegion> chosen = chooseRegion(opened, rules);
  if (!chosen) return std::nullopt;
  Candidate k;
  k.mask = chosen->mask;
  if (c.p.wallGapPx > 0) {  // tips and a thin rim back, but no more than wallGapPx into a channel
    cv::Mat near;
    cv::dilate(k.mask, near, disk(c.p.wallGapPx));
    k.mask = fillHoles(connectedTo(k.mask | (region & near), k.mask));
  }
  k.contrast = ringContrast(c.score, k.mask);
  if (k.contrast < c.p.minContrast) return std::nullopt;
  k.how = chosen->how;
  k.threshold = t;
  k.shape = measureMask(k.mask, c.gradient);
  return k;
}

bool withinPrior(const Candidate& k, const Context& c) {
  if (c.priorArea <= 0) return true;
  return withinAreaRatio(k.shape.area / c.priorArea, c.p.maxAreaRatio);
}

// Thresholds evenly between the score's 0.5th and 99.5th percentile.
std::vector<double> thresholds(const cv::Mat& score, int steps) {
  std::vector<float> v(score.begin<float>(), score.end<float>());
  const auto at = [&v](double q) {
    auto it = v.begin() + std::ptrdiff_t(q * double(v.size() - 1));
    std::nth_element(v.begin(), it, v.end());
    return double(*it);
  };
  const double lo = at(0.005), hi = at(0.995);
  std::vector<double> out;
  if (!(hi > lo)) return out;
  for (int i = 1; i <= steps; ++i) out.push_back(lo + (hi - lo) * i / steps);
  return out;
}

// Within a tier: the outline on the strongest edge, weighed by solidity — a lumen is compact; a
// region that stops halfway through the content or escapes through a gap in the wall is not.
double merit(const Candidate& k) { return k.shape.edgeStrength * k.shape.solidity * k.shape.solidity; }

// How much a candidate is preferred before its edge strength counts: within the prior's area
// range, then at the seed or the prior rather than merely near the seed.
// A region that merely has the prior's size ("moved") ranks with the nearest ones.
int tier(const Candidate& k, const Context& c) {
  return 2 * withinPrior(k, c) + (k.how != "nearest" && k.how != "moved");
}

// The candidate on the strongest edge among those of the best tier: every 4th threshold first,
// then the thresholds around the best of those.
std::optional<Candidate> bestCandidate(const Context& c) {
  const std::vector<double> ts = thresholds(c.score, c.p.thresholdSteps);
  std::optional<Candidate> best;
  int bestTier = -1;
  size_t bestAt = 0;
  auto consider = [&](size_t i) {
    std::optional<Candidate> k = candidateAt(c, ts[i]);
    if (!k) return;
    const int kt = tier(*k, c);
    if (kt > bestTier || (kt == bestTier && merit(*k) > merit(*best))) {
      best = std::move(k);
      bestTier = kt;
      bestAt = i;
    }
  };
  constexpr size_t kCoarse = 4;
  for (size_t i = kCoarse / 2; i < ts.size(); i += kCoarse) consider(i);
  if (!best) return best;
  const size_t centre = bestAt;
  for (size_t i = centre >= kCoarse ? centre - kCoarse + 1 : 0; i < std::min(ts.size(), centre + kCoarse); ++i)
    if (i != centre) consider(i);
  return best;
}

}  // namespace

SectionLumen segmentSection(const cv::Mat& rgb, cv::Point2d seed, const cv::Mat& previous, const LumenParams& p) {
  const cv::Mat score = tissueScore(rgb, p.scoreSigmaPx, p.textureWeight);
  const bool havePrior = !previous.empty() && previous.size() == rgb.size() && cv::countNonZero(previous) > 0;
  const Context c{score,
                  gradientMagnitude(score),
                  seed,
                  havePrior ? previous : cv::Mat(),
                  havePrior ? double(cv::countNonZero(previous)) : 0.0,
                  p};
  SectionLumen out;
  const std::optional<Candidate> best = bestCandidate(c);
  if (!best) {
    out.report.how = "no region paler than its surroundings near the seed";
    return out;
  }
  cv::Mat mask = snapToEdge(totalOpticalDensity(rgb), best->mask, p.edgeReachPx);
  if (p.closeRadiusPx > 0) cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, disk(p.closeRadiusPx));
  if (p.smoothRadiusPx > 0) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, disk(p.smoothRadiusPx));
  mask = fillHoles(mask);
  out.mask = mask;
  out.report.status = LumenStatus::Ok;
  out.report.how = best->how;
  out.report.threshold = best->threshold;
  out.report.contrast = best->contrast;
  out.report.shape = measureMask(mask, c.gradient);
  flagShape(out.report, p.flagLimits());
  return out;
}

namespace {

// Section k of the stack rendered into the frame; empty when the slide cannot be read.
cv::Mat renderSection(const RoiFrame& f, int k) {
  try {
    return renderWarped(*openSlide(f.files[size_t(k)]), f.toRef[size_t(k)], f.downsample, frameRect(f));
  } catch (const IoError&) {
    if (k == f.reference) throw;
    return {};
  }
}

}  // namespace

LumenStack segmentLumen(const RoiFrame& frame, const LumenParams& params, Progress& progress,
                        std::optional<cv::Point2d> seed0) {
  check::throwIfInvalid(params.validate(), "lumen parameters");
  const cv::Rect& box = frame.roi.box0;
  const cv::Point2d s0 = seed0.value_or(cv::Point2d(box.x + box.width / 2.0, box.y + box.height / 2.0));
  if (!cv::Rect2d(box).contains(s0)) throw UsageError("seed", "the seed lies outside the ROI " + frame.roi.name);
  const cv::Point2d seed((s0.x - box.x) / frame.downsample - 0.5, (s0.y - box.y) / frame.downsample - 0.5);
  RegisteredMasks out = emptyMasks(frame);
  const int n = int(frame.files.size());
  std::vector<LumenSectionReport> rep(static_cast<size_t>(n));
  int done = 0;
  // Reference first, then outwards: each section seeded deep inside its neighbour's lumen, which
  // is also the prior when it is `ok`. A flagged neighbour whose mask is still of the size of the
  // last `ok` lumen on the reference's side (a lumen leaving the box, a ragged outline) seeds
  // without a prior; one that is not (a leak, a tear, nothing found) is passed over: that `ok`
  // lumen seeds and is the prior, so a leak spreads neither its mask nor its seed.
  // "Flagged" here is what the section's own shape says (border, solidity) or nothing found: the
  // area flags against the neighbours come at the end (flagSections), so a compact leak that keeps
  // off the ROI border still passes as `ok`. Holding a section to its prior's area here as well was
  // tried: on small-vessels seed 8 it passed over a lumen that had shrunk to half and lost the
  // vessel for ten sections, and it changed nothing elsewhere.
  auto area = [&](int i) { return double(cv::countNonZero(out.sections[size_t(i)])); };
  auto run = [&](int k, int step) {
    progress.report(ProgressStage::Lumen, done++, n, frame.files[size_t(k)]);
    const cv::Mat rgb = renderSection(frame, k);
    if (rgb.empty()) {
      rep[size_t(k)].status = LumenStatus::Unreadable;
      rep[size_t(k)].how = "the slide cannot be read";
      return;
    }
    int from = k - step;
    bool prior = step != 0 && rep[size_t(from)].status == LumenStatus::Ok;
    if (step != 0 && !prior) {
      int good = from;
      while (good != frame.reference && rep[size_t(good)].status != LumenStatus::Ok) good -= step;
      const bool sized = withinAreaRatio(area(from) / std::max(1.0, area(good)), params.maxAreaRatio);
      if (rep[size_t(good)].status == LumenStatus::Ok && !sized) from = good, prior = true;
    }
    const cv::Mat near = step != 0 ? out.sections[size_t(from)] : cv::Mat();
    const cv::Point inside = interiorPoint(near);
    SectionLumen r = segmentSection(rgb, inside.x >= 0 ? cv::Point2d(inside) : seed, prior ? near : cv::Mat(), params);
    out.sections[size_t(k)] = r.mask.empty() ? cv::Mat::zeros(rgb.size(), CV_8UC1) : r.mask;
    rep[size_t(k)] = std::move(r.report);
  };
  run(frame.reference, 0);
  for (int k = frame.reference + 1; k < n; ++k) run(k, +1);
  for (int k = frame.reference - 1; k >= 0; --k) run(k, -1);
  progress.report(ProgressStage::Lumen, n, n);
  flagSections(rep, params.flagLimits());
  return {std::move(out), std::move(rep)};
}

}  // namespace wsi
