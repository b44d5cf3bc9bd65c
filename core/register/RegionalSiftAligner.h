#pragma once
// Stage 3: regional registration of one ROI between two slices, multi-resolution, by SIFT matches
// with appended spatial coordinates, 56 rigid proposals from triples, selection by a cost inside
// the ROI, composition F* = F0 · F1 · … · Fk.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Progress.h"
#include "core/common/Status.h"
#include "core/common/Transform.h"
#include "core/io/SlideSource.h"
#include "core/register/LocalMisfit.h"
#include "core/register/RegionalParams.h"
#include "core/register/RoiFeatures.h"
#include "core/stain/StainSeparation.h"

namespace wsi {

// Why a level kept the incoming estimate, machine-readable (LevelResult::message says it in words).
// Inconsistent: the pair disagrees with the stack-level solution over the skip pairs (StackParams).
// Misaligned / Deformed: the tissue inside the registered box still moves (RegionalParams::flagMisfitPx).
// TissueMoves: an affine fit of the box moves its tissue away from the rigid result (TissueCheck.h).
enum class LevelIssue {
  None,
  FewMatches,
  JumpRejected,
  RoiTooSmall,
  PairShiftTooLarge,
  Inconsistent,
  Misaligned,
  Deformed,
  TissueMoves
};
template <>
struct EnumNames<LevelIssue> {
  static constexpr std::pair<LevelIssue, std::string_view> names[] = {
      {LevelIssue::None, "none"},
      {LevelIssue::FewMatches, "few-matches"},
      {LevelIssue::JumpRejected, "jump-rejected"},
      {LevelIssue::RoiTooSmall, "roi-too-small"},
      {LevelIssue::PairShiftTooLarge, "pair-shift-too-large"},
      {LevelIssue::Inconsistent, "inconsistent"},
      {LevelIssue::Misaligned, "misaligned"},
      {LevelIssue::Deformed, "deformed"},
      {LevelIssue::TissueMoves, "tissue-moves"}};
};

struct LevelResult {
  int level = 0;
  int keypointsFixed = 0, keypointsMoving = 0;
  int matches = 0;
  int proposals = 0;
  int chosen = -1;                             // index of the chosen proposal; -1 = the incoming estimate was kept
  double costBefore = 0;                       // cost of the incoming estimate (identity at this level)
  double costAfter = 0;                        // cost of the chosen one (<= costBefore)
  double agreement = 0;                        // fraction of proposals that agree with the chosen one within 2 px
  double sharpness = 0;                        // RoiCost::sharpness at the level's estimate
  Transform estimate = Transform::Identity();  // F_r in level-r ROI-local px (moving -> fixed)
  StageStatus status = StageStatus::Ok;
  std::string message;
  LevelIssue issue = LevelIssue::None;
  bool fixedReused = false;  // the fixed image came from the previous pair (RegionalParams::reuseFixedImages)
  LocalMisfit misfit;        // measured on the base level and the level-0 refinement only
  double renderSeconds = 0, describeSeconds = 0, selectSeconds = 0;  // reading+warping, SIFT, matching+proposals
};

// One level: `fixed` and `moving` are RGB images of the same ROI, the moving one already warped by
// the incoming estimate. Returns F_r in their pixel frame.
LevelResult alignRoiLevel(const cv::Mat& fixedRgb, const cv::Mat& movingRgb, const RegionalParams& params,
                          Progress& progress);
// The same on images already described (describeRoi).
LevelResult alignRoiLevel(const RoiImage& fixed, const RoiImage& moving, const RegionalParams& params,
                          Progress& progress);

// One level's image of a slice around an ROI, kept from the pair in which the slice was the moving
// one: the next pair, where it is the fixed one, matches against it instead of reading, warping and
// describing the slice again. The match is then made in the frame the image was rendered in and
// mapped into the slice's final frame, which is exact for rigid transforms.
struct LevelImage {
  int level = 0;
  cv::Rect2d rect;                          // reference-frame level-0 rectangle that was rendered
  Transform toRef = Transform::Identity();  // slice level-0 -> the frame it was rendered in
  RoiImage image;
};
using LevelImages = std::vector<LevelImage>;

struct RegionalResult {
  Transform movingToRef = Transform::Identity();  // level 0, moving slice -> reference frame
  std::vector<LevelResult> levels;                // coarsest first
  StageStatus status = StageStatus::Ok;           // Fallback if any level fell back
  double confidence = 0;
  LocalMisfit misfit;  // of the finest level that ran Ok
  cv::Rect context0;   // the larger box registered instead of the ROI's (empty: the ROI's)
  double seconds = 0;
  LevelImages movingImages;  // the moving slice's level images (reused by the next pair)
};

// ROI^r for level r: centre of `roi0` and the same pixel size at level r (so 2^r × the level-0
// size in level-0 px), clipped to `bounds0` (the reference slice's level-0 extent).
cv::Rect2d roiAtLevel(const cv::Rect& roi0, int r, cv::Size bounds0);
// The box a ROI is registered on: `roi0` enlarged about its centre to at least `minSide` px a side
// (RegionalParams::minContextPx), clipped to `bounds0`; `roi0` itself when it is large enough.
cv::Rect contextBox(const cv::Rect& roi0, int minSide, cv::Size bounds0);
// The finest level used for `roi0`: the smallest b with max(side) / 2^b <= maxSide.
int roiBaseLevel(const cv::Rect& roi0, int maxSide);

// One slice of a pair as the regional stage sees it.
struct RegionalSlice {
  const SlideSource* slide = nullptr;
  Transform toRef = Transform::Identity();  // fixed: its placement; moving: the incoming estimate
  StainBasis stain;                         // the slide's stain vectors (RoiImage's channel)
  const LevelImages* images = nullptr;      // fixed: its level images from the previous pair (may be null)
};

struct RegionalInput {
  RegionalSlice fixed, moving;
  cv::Rect roi0;      // level-0 px of the reference slice
  cv::Size refSize0;  // the reference slice's level-0 size
  // Measure the registered box and flag it (LocalMisfit): consecutive pairs only — a skip pair
  // spans two sections, and a flag there would drop its edge from the stack-level solution.
  bool checkBox = true;
};

// All levels for one pair: the moving slice registered onto the (already registered) fixed one
// around the ROI. The result carries the moving slice's level images for the next pair.
RegionalResult registerRegion(const RegionalInput& input, const RegionalParams& params, Progress& progress);

// A level above the base one only steers the next, so too few matches there (a small box seen at
// half its px size holds little texture) costs nothing when the finer levels confirm the estimate:
// every one that ran is Ok with at least kConfirmingAgreement of its proposals agreeing. Then the
// `misses` (indices into `levels`, coarse to fine) become Skipped and this returns true; false when
// a finer level did not confirm (the ROI is then flagged, as before).
constexpr double kConfirmingAgreement = 0.5;
bool confirmCoarseMisses(std::vector<LevelResult>& levels, const std::vector<size_t>& misses);

}  // namespace wsi
