#include "core/register/RegionalSiftAligner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/register/WarpedRegion.h"

namespace wsi {

cv::Rect contextBox(const cv::Rect& roi0, int minSide, cv::Size bounds0) {
  if (roi0.width >= minSide && roi0.height >= minSide) return roi0;
  const int w = std::max(roi0.width, minSide), h = std::max(roi0.height, minSide);
  const cv::Rect grown(roi0.x + (roi0.width - w) / 2, roi0.y + (roi0.height - h) / 2, w, h);
  const cv::Rect clipped = grown & cv::Rect(cv::Point(0, 0), bounds0);
  return clipped.contains(roi0.tl()) && clipped.contains(roi0.br() - cv::Point(1, 1)) ? clipped : roi0;
}

int roiBaseLevel(const cv::Rect& roi0, int maxSide) {
  int b = 0;
  while (std::max(roi0.width, roi0.height) > std::ldexp(double(maxSide), b)) ++b;
  return b;
}

cv::Rect2d roiAtLevel(const cv::Rect& roi0, int r, cv::Size bounds0) {
  const double s = std::ldexp(1.0, r);
  const double cx = roi0.x + roi0.width / 2.0, cy = roi0.y + roi0.height / 2.0;
  const double w = roi0.width * s, h = roi0.height * s;
  const double x0 = std::max(0.0, cx - w / 2), y0 = std::max(0.0, cy - h / 2);
  const double x1 = std::min<double>(bounds0.width, cx + w / 2);
  const double y1 = std::min<double>(bounds0.height, cy + h / 2);
  return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

namespace {

constexpr double kMinCoarseSidePx = 384;

cv::Rect centralCrop(const cv::Rect& roi0, int maxSide) {
  const int w = std::min(roi0.width, maxSide), h = std::min(roi0.height, maxSide);
  return {roi0.x + (roi0.width - w) / 2, roi0.y + (roi0.height - h) / 2, w, h};
}

// F_r found in level-r ROI-local px -> level-0 reference px: shift by the ROI origin, scale by 2^r.
Transform roiLocalToLevel0(const Transform& f, const cv::Rect2d& roi, double ds) {
  const Transform local = levelToLevel0(f, ds);
  return rigid(0, roi.x, roi.y) * local * rigid(0, -roi.x, -roi.y);
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The fixed slice's image of level r from the previous pair, if its final placement `fixedToRef`
// is close enough to the one it was rendered with that it shows the same part of the slice.
const LevelImage* reusable(const LevelImages* images, int r, const cv::Rect2d& roi, const Transform& fixedToRef,
                           const RegionalParams& p) {
  if (!images || !p.reuseFixedImages) return nullptr;
  for (const LevelImage& li : *images) {
    if (li.level != r || li.rect != roi || li.image.grey.empty()) continue;
    const Transform c = fixedToRef * li.toRef.inverse();
    const cv::Point2d centre(roi.x + roi.width / 2, roi.y + roi.height / 2);
    const double shift = cv::norm(apply(c, centre) - centre);
    if (shift <= p.reuseMaxShiftFraction * std::max(roi.width, roi.height) &&
        std::abs(rotationAngle(c)) <= 2.0 * CV_PI / 180)
      return &li;
  }
  return nullptr;
}

// One level to run: which, at what pixel size, over which part of the reference frame.
struct LevelSpec {
  int r = 0;
  double ds = 1;
  cv::Rect2d roi;
  bool measureMisfit = false;
  Transform movingToRef = Transform::Identity();  // the estimate of the coarser levels
};

// What one level gives: its report, the refined estimate and the moving slice's image (kept for the
// next pair, where this slice is the fixed one).
struct LevelRun {
  LevelResult level;
  Transform movingToRef = Transform::Identity();
  LevelImage movingImage;
};

// Level r of one pair. The match is made in the frame of the fixed image (its final frame, or the
// frame a reused image was rendered in; `toFinal` maps that frame into the final one).
LevelRun runLevel(const RegionalInput& in, const LevelSpec& spec, const RegionalParams& params, Progress& progress) {
  const int r = spec.r;
  const double ds = spec.ds;
  const cv::Rect2d& roi = spec.roi;
  const Transform& fixedToRef = in.fixed.toRef;
  auto t0 = std::chrono::steady_clock::now();
  const LevelImage* cached = reusable(in.fixed.images, r, roi, fixedToRef, params);
  const Transform toFinal = cached ? Transform(fixedToRef * cached->toRef.inverse()) : Transform::Identity();
  const Transform movingRender = toFinal.inverse() * spec.movingToRef;
  cv::Mat fixedRgb;
  if (!cached) fixedRgb = renderWarped(*in.fixed.slide, fixedToRef, ds, roi);
  const cv::Mat movingRgb = renderWarped(*in.moving.slide, movingRender, ds, roi);
  const double renderSeconds = since(t0);
  t0 = std::chrono::steady_clock::now();
  RoiImage fresh, movingImage;
  cv::parallel_for_(cv::Range(cached ? 1 : 0, 2), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      if (i == 0) fresh = describeRoi(fixedRgb, params, in.fixed.stain);
      else movingImage = describeRoi(movingRgb, params, in.moving.stain);
    }
  });
  const double describeSeconds = since(t0);
  progress.check();
  t0 = std::chrono::steady_clock::now();
  LevelResult level = alignRoiLevel(cached ? cached->image : fresh, movingImage, params, progress);
  level.level = r;
  level.fixedReused = cached != nullptr;
  level.renderSeconds = renderSeconds;
  level.describeSeconds = describeSeconds;
  level.selectSeconds = since(t0);
  if (spec.measureMisfit && level.status == StageStatus::Ok)
    level.misfit =
        measureLocalMisfit(cached ? cached->image : fresh, movingImage, level.estimate, ds, params.misfitMinResponse);
  // F* = F0 · F1 · … · Fk: each finer level's estimate is applied after the coarser ones.
  const Transform refined = toFinal * compose(roiLocalToLevel0(level.estimate, roi, ds), movingRender);
  return {std::move(level), refined, {r, roi, movingRender, std::move(movingImage)}};
}

constexpr int kMinBlocksForMedian = 3;

// A pair whose registered box still moves inside is flagged, its estimate kept (LocalMisfit.h).
void flagMisfit(RegionalResult& result, const RegionalParams& params, double& confidence) {
  const LocalMisfit& m = result.misfit;
  if (!m.known() || result.status != StageStatus::Ok) return;
  char text[200];
  LevelResult note;
  note.level = -1;
  note.status = StageStatus::Fallback;
  // Thresholds in px of the level measured (as the stack-level check scales by 2^base); a median
  // needs at least kMinBlocksForMedian blocks: one fooled block must not decide.
  const double unit = std::max(1.0, m.levelDs);
  if (m.blocks >= kMinBlocksForMedian && m.medianPx > params.flagMisfitPx * unit) {
    note.issue = LevelIssue::Misaligned;
    std::snprintf(text, sizeof text,
                  "the tissue in the box is still %.1f px apart after registration (median of %d "
                  "blocks); estimate kept",
                  m.medianPx, m.blocks);
    confidence = 0;
  } else if (std::isfinite(m.secondPx) && m.secondPx > params.flagDeformationPx * unit) {
    note.issue = LevelIssue::Deformed;
    std::snprintf(text, sizeof text,
                  "the tissue inside the box is deformed: two of its blocks are still %.1f px or more apart "
                  "(fold, compression or tear?); estimate kept",
                  m.secondPx);
    confidence = std::min(confidence, 0.05);
  } else {
    return;
  }
  note.message = text;
  result.status = StageStatus::Fallback;
  result.levels.push_back(note);
}

}  // namespace

bool confirmCoarseMisses(std::vector<LevelResult>& levels, const std::vector<size_t>& misses) {
  if (misses.empty()) return true;
  bool confirmed = false, refuted = false;
  for (size_t i = misses.front() + 1; i < levels.size(); ++i) {
    const LevelResult& l = levels[i];
    const bool miss = std::find(misses.begin(), misses.end(), i) != misses.end();
    if (miss || l.status == StageStatus::Skipped) continue;  // skipped: a level-0 refinement, never flags
    (l.status == StageStatus::Ok && l.agreement >= kConfirmingAgreement ? confirmed : refuted) = true;
  }
  if (!confirmed || refuted) return false;
  for (size_t i : misses) {
    levels[i].status = StageStatus::Skipped;
    levels[i].message += "; the finer levels confirm the estimate";
  }
  return true;
}

RegionalResult registerRegion(const RegionalInput& in, const RegionalParams& params, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const cv::Rect roi0 = contextBox(in.roi0, params.minContextPx, in.refSize0);
  const cv::Size refSize0 = in.refSize0;
  const Transform& movingToRef = in.moving.toRef;
  RegionalResult result;
  result.movingToRef = movingToRef;
  if (roi0 != in.roi0) result.context0 = roi0;
  double confidence = 1.0;
  // A box larger than maxRoiSide runs the paper's levels from a coarser base level b, then refines
  // at level 0 on the central maxRoiSide px (which may lie inside a huge lumen: that refinement is
  // kept only when it finds enough matches, and never flags the pair).
  const int base = roiBaseLevel(roi0, params.maxRoiSide);
  // Coarse levels are analysed at coarseLevelScale of the ROI's px size, but never below
  // kMinCoarseSidePx: a small box keeps its full size there (SIFT needs the pixels; without this
  // floor the coarsest level of a 368 px box on the tiny stack found 2 matches and fell back).
  const double roiSide = std::max(roi0.width, roi0.height) / std::ldexp(1.0, base);
  const double coarseScale = std::max(params.coarseLevelScale, std::min(1.0, kMinCoarseSidePx / roiSide));
  std::vector<size_t> coarseMisses;  // levels above the base one that found too few matches
  for (int r = base + params.levels - 1; r >= 0; --r) {
    progress.check();
    const bool refinement = r < base;
    // Levels above the base one only steer the next: analysed at coarseLevelScale × the ROI's px size.
    const double ds = std::ldexp(1.0, r) / (r > base ? coarseScale : 1.0);
    if (refinement && r > 0) continue;  // one refinement at level 0 is enough after the base level
    const cv::Rect2d roi = refinement ? roiAtLevel(centralCrop(roi0, params.maxRoiSide), r, refSize0)
                                      : roiAtLevel(roi0, r - base, refSize0);
    LevelResult level;
    level.level = r;
    if (roi.width < 16 * ds || roi.height < 16 * ds) {
      level.status = StageStatus::Fallback;
      level.message = "ROI outside the reference image or too small";
      level.issue = LevelIssue::RoiTooSmall;
    } else {
      LevelRun run = runLevel(in, {r, ds, roi, in.checkBox && r <= base, result.movingToRef}, params, progress);
      level = std::move(run.level);
      result.movingToRef = run.movingToRef;
      result.movingImages.push_back(std::move(run.movingImage));
    }
    if (level.misfit.known()) result.misfit = level.misfit;  // coarse to fine: the finest one stays
    if (refinement && level.status != StageStatus::Ok) {
      level.status = StageStatus::Skipped;  // the estimate of the coarser levels stands
      result.levels.push_back(level);
      continue;
    }
    if (r > base && level.issue == LevelIssue::FewMatches) {  // judged once the finer levels have run
      coarseMisses.push_back(result.levels.size());
      result.levels.push_back(level);
      continue;
    }
    if (level.status != StageStatus::Ok) result.status = StageStatus::Fallback;
    confidence = std::min(confidence, level.status == StageStatus::Ok ? std::max(level.agreement, 0.05) : 0.0);
    result.levels.push_back(level);
  }
  if (!confirmCoarseMisses(result.levels, coarseMisses)) {
    result.status = StageStatus::Fallback;
    confidence = 0;
  }
  // A pair whose regional result moved the ROI centre far from the whole-tissue estimate most likely
  // locked onto a look-alike structure: keep the incoming estimate, flagged (docs/architecture.md, stage 3).
  const cv::Point2d c(roi0.x + roi0.width / 2.0, roi0.y + roi0.height / 2.0);
  const double shift = cv::norm(apply(result.movingToRef, apply(Transform(movingToRef.inverse()), c)) - c);
  if (shift > params.maxPairShiftFraction * std::max(roi0.width, roi0.height)) {
    result.movingToRef = movingToRef;
    result.status = StageStatus::Fallback;
    result.misfit = {};
    confidence = 0;
    LevelResult note;
    note.level = -1;
    note.status = StageStatus::Fallback;
    note.issue = LevelIssue::PairShiftTooLarge;
    note.message = "regional result moved the ROI centre " + std::to_string(int(shift)) +
                   " px from the whole-tissue estimate; whole-tissue estimate kept";
    result.levels.push_back(note);
  }
  flagMisfit(result, params, confidence);
  result.confidence = confidence;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace wsi
