#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "core/common/Error.h"
#include "core/metrics/GroundTruth.h"
#include "core/metrics/RegistrationEvaluation.h"
#include "core/project/ResultJson.h"
#include "core/register/RegistrationIo.h"
#include "core/register/StackRegistrar.h"
#include "core/synth/StackGenerator.h"

using namespace wsi;
namespace fs = std::filesystem;

namespace {

// One tiny generated stack (4 sections of 1024², any rotation, artefacts) shared by the tests.
class StackRegistrarTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_dir = std::string(WSI_TEST_TMP_DIR) + "/registrar-tiny";
    if (!fs::exists(s_dir + "/ground_truth.json")) {
      // ctest runs tests in parallel processes: generate privately, then rename into place once.
      const std::string mine = s_dir + ".tmp" + std::to_string(::getpid());
      generateStack(synthPreset("tiny"), mine, Progress::none());
      std::error_code ec;
      fs::rename(mine, s_dir, ec);
      if (ec) fs::remove_all(mine);
    }
    s_truth = readGroundTruth(s_dir);
  }
  static std::vector<std::string> files() {
    std::vector<std::string> f;
    for (const auto& s : s_truth.sections) f.push_back(s.file);
    return f;
  }
  static RoiSpec roi(int k) { return {s_truth.vessels[k].id, s_truth.vessels[k].roi}; }

  static std::string s_dir;
  static GroundTruth s_truth;
};
std::string StackRegistrarTest::s_dir;
GroundTruth StackRegistrarTest::s_truth;

}  // namespace

TEST_F(StackRegistrarTest, RecoversTheStackAroundAVessel) {
  const StackRegistration reg = registerStack(files(), {roi(1)}, RegistrationParams{}, Progress::none());
  ASSERT_EQ(reg.pairs.size(), 3u);
  const RegistrationEvaluation ev = evaluateRegistration(s_truth, reg, false);
  const auto& v = ev.vessels.at(0).variants;
  auto find = [&](const std::string& name) {
    for (const auto& s : v)
      if (s.variant == name) return s;
    ADD_FAILURE() << "no variant " << name;
    return VariantScore{};
  };
  const VariantScore none = find("none"), regional = find("regional"), truth = find("truth");
  EXPECT_LT(none.dice.mean, 0.3);                        // the sections really are moved
  EXPECT_GT(regional.dice.mean, 0.9 * truth.dice.mean);  // close to the ceiling
  EXPECT_LE(regional.treMedian, 2.0);
  EXPECT_LE(regional.treMax, 6.0);
}

TEST_F(StackRegistrarTest, ReferenceInTheMiddleChainsBothWays) {
  RegistrationParams p;
  p.reference = 2;
  const StackRegistration reg = registerStack(files(), {roi(0)}, p, Progress::none());
  EXPECT_TRUE(reg.finalToRef[0][2].isApprox(Transform::Identity()));
  const RegistrationEvaluation ev = evaluateRegistration(s_truth, reg, false);
  for (const auto& s : ev.vessels[0].variants)
    if (s.variant == "regional") {
      EXPECT_LE(s.treMedian, 2.5);
    }
}

TEST_F(StackRegistrarTest, RoiOutsideOrEmptyIsAClearError) {
  const auto f = files();
  EXPECT_THROW(registerStack(f, {{"out", {5000, 5000, 100, 100}}}, {}, Progress::none()), UsageError);
  EXPECT_THROW(registerStack(f, {{"zero", {100, 100, 0, 50}}}, {}, Progress::none()), UsageError);
  try {
    registerStack(f, {{"edge", {1000, 1000, 100, 100}}}, {}, Progress::none());
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the reference slice"), std::string::npos);
  }
}

TEST_F(StackRegistrarTest, UnreadableSliceFailsThatPairAndTheStackGoesOn) {
  auto f = files();
  const std::string broken = std::string(WSI_TEST_TMP_DIR) + "/registrar-broken.tif";
  { std::ofstream(broken) << "not a slide"; }
  f.insert(f.begin() + 2, broken);
  const StackRegistration reg = registerStack(f, {roi(1)}, {}, Progress::none());
  ASSERT_EQ(reg.sliceStatus.size(), 5u);
  EXPECT_EQ(reg.sliceStatus[2], StageStatus::Failed);
  EXPECT_EQ(reg.sliceStatus[3], StageStatus::Ok);
  int failed = 0;
  for (const auto& p : reg.pairs) {
    failed += p.status == StageStatus::Failed;
    if (p.moving == 3) {
      EXPECT_EQ(p.fixed, 1);  // registered onto the last readable slice
    }
  }
  EXPECT_EQ(failed, 1);
}

TEST_F(StackRegistrarTest, SliceWithoutTissueIsFlaggedNotFatal) {
  auto f = files();
  const std::string blank = std::string(WSI_TEST_TMP_DIR) + "/registrar-blank-" + std::to_string(::getpid()) + ".png";
  cv::imwrite(blank, cv::Mat(1024, 1024, CV_8UC3, cv::Scalar::all(255)));
  f.insert(f.begin() + 1, blank);
  const StackRegistration reg = registerStack(f, {roi(1)}, {}, Progress::none());
  ASSERT_EQ(reg.pairs.size(), 4u);
  EXPECT_EQ(reg.pairs[0].whole.status, StageStatus::Failed);  // no tissue: the search has nothing to align
  EXPECT_NE(reg.pairs[0].status, StageStatus::Ok);            // and the pair is flagged
  std::filesystem::remove(blank);
}

TEST_F(StackRegistrarTest, RegionalJumpFromWholeTissueFallsBackFlagged) {
  RegistrationParams p;
  p.regional.maxPairShiftFraction = 1e-9;  // any regional correction counts as a jump
  // A coarse whole-tissue estimate (refined at 128 px, 8 level-0 px per px) that the regional stage
  // must correct on every pair: at the default 512 px it is often kept as it is on this tiny stack.
  p.wholeTissue.refine.maxSide = 128;
  p.wholeTissue.refine.levels = 1;
  const StackRegistration reg = registerStack(files(), {roi(1)}, p, Progress::none());
  for (const auto& pair : reg.pairs) {
    ASSERT_EQ(pair.regional.size(), 1u);
    EXPECT_EQ(pair.regional[0].status, StageStatus::Fallback);
    EXPECT_EQ(pair.status, StageStatus::Fallback);
    EXPECT_TRUE(reg.regionalToRef[0][pair.moving].isApprox(reg.wholeToRef[pair.moving], 1e-9));
  }
}

TEST_F(StackRegistrarTest, CancelStopsWithinASecond) {
  CancelToken token;
  Progress progress(nullptr, &token);
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    token.cancel();
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(registerStack(files(), {roi(0), roi(1), roi(2)}, {}, progress), Cancelled);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  canceller.join();
  EXPECT_LT(s, 0.3 + 1.0);
}

TEST_F(StackRegistrarTest, TransformsFileRoundTrips) {
  const StackRegistration reg = registerStack(files(), {roi(0)}, RegistrationParams{}, Progress::none());
  const std::string out = std::string(WSI_TEST_TMP_DIR) + "/registrar-out";
  fs::remove_all(out);
  writeRegistration(out, reg, RegistrationParams{});
  const StackTransforms t = readTransformsJson(out + "/transforms.json");
  ASSERT_EQ(t.files.size(), reg.files.size());
  for (size_t i = 0; i < t.files.size(); ++i) EXPECT_TRUE(t.finalToRef[0][i].isApprox(reg.finalToRef[0][i], 1e-12));
  EXPECT_EQ(t.rois[0].box0, reg.rois[0].box0);
  // The result in memory converts to what the file reads back (one type for a loaded result).
  const StackTransforms m = reg;
  EXPECT_EQ(m.reference, t.reference);
  EXPECT_EQ(m.files, t.files);
  ASSERT_EQ(m.rois.size(), t.rois.size());
  EXPECT_EQ(m.rois[0].name, t.rois[0].name);
  for (size_t i = 0; i < t.files.size(); ++i) {
    EXPECT_TRUE(m.wholeToRef[i].isApprox(t.wholeToRef[i], 1e-12));
    EXPECT_TRUE(m.regionalToRef[0][i].isApprox(t.regionalToRef[0][i], 1e-12));
    EXPECT_TRUE(m.finalToRef[0][i].isApprox(t.finalToRef[0][i], 1e-12));
  }
  EXPECT_TRUE(fs::exists(out + "/report.csv") && fs::exists(out + "/params.json"));
  // A malformed or non-finite transforms file is a clear error naming the file.
  {
    std::ofstream(out + "/bad.json")
        << R"({"reference":0,"rois":[],"slices":[{"file":"a","whole_tissue":[[1,0,NaN]]}]})";
  }
  EXPECT_THROW(readTransformsJson(out + "/bad.json"), IoError);
}

// Reusing the fixed slice's level images from the previous pair gives the same registration as
// rendering and describing it again, and is used for every pair after the first.
TEST_F(StackRegistrarTest, ReusedFixedImagesGiveTheSameResult) {
  RegistrationParams fresh;
  fresh.regional.reuseFixedImages = false;
  const StackRegistration a = registerStack(files(), {roi(0)}, fresh, Progress::none());
  const StackRegistration b = registerStack(files(), {roi(0)}, RegistrationParams{}, Progress::none());
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  const cv::Rect box = roi(0).box0;
  const cv::Point2d c(box.x + box.width / 2.0, box.y + box.height / 2.0);
  for (size_t i = 0; i < b.pairs.size(); ++i) {
    const int m = b.pairs[i].moving;
    const Transform ta = a.finalToRef[0][m].inverse(), tb = b.finalToRef[0][m].inverse();
    EXPECT_LT(cv::norm(apply(ta, c) - apply(tb, c)), 1.0) << "slice " << m;
    int reused = 0;
    for (const auto& l : b.pairs[i].regional[0].levels) reused += l.fixedReused;
    for (const auto& l : a.pairs[i].regional[0].levels) EXPECT_FALSE(l.fixedReused);
    if (i == 0) EXPECT_EQ(reused, 0);  // the reference slice was never a moving one
    else EXPECT_GT(reused, 0) << "pair " << i;
  }
}

// A small box (under 384 px at the base level) keeps its full size at the coarse levels: every
// level of the tiny stack finds its 8 matches and no pair is flagged (with the coarse levels at half
// size the coarsest level found 2 matches and fell back).
TEST_F(StackRegistrarTest, SmallBoxesFindMatchesAtEveryLevel) {
  RegistrationParams p;
  p.reference = 1;
  const StackRegistration reg = registerStack(files(), {roi(1), roi(0)}, p, Progress::none());
  for (const auto& pair : reg.pairs) {
    EXPECT_EQ(pair.status, StageStatus::Ok) << pair.moving << ": " << pair.message;
    for (const auto& rr : pair.regional)
      for (const auto& l : rr.levels) EXPECT_GE(l.matches, 7) << "pair " << pair.moving << " level " << l.level;
  }
}

// Stack-level consistency: every pair after the first of a direction is also registered onto the
// slice two back, the placements are solved over both kinds of pair, the result stays as accurate
// as the chain's, and the checks read back from report.json (projects embed it).
TEST_F(StackRegistrarTest, SkipPairsAreSolvedJointlyAndReadBack) {
  RegistrationParams p;
  p.stack.skipPairs = true;
  const StackRegistration reg = registerStack(files(), {roi(1)}, p, Progress::none());
  ASSERT_EQ(reg.pairs.size(), 3u);
  int skips = 0;
  for (const PairReport& pair : reg.pairs) {
    ASSERT_EQ(pair.stack.size(), 1u) << "pair " << pair.moving;
    const StackCheck& c = pair.stack[0];
    if (c.skipFixed >= 0) {
      ++skips;
      EXPECT_EQ(c.skipFixed, pair.fixed - 1);
      EXPECT_EQ(c.skipStatus, StageStatus::Ok);
      EXPECT_EQ(c.skipFineStatus, StageStatus::Skipped);  // the fine stage is off
      EXPECT_LT(c.skipResidualPx, 3.0);
    }
    EXPECT_TRUE(std::isfinite(c.residualPx));
    EXPECT_LT(c.residualPx, 3.0) << "pair " << pair.moving;
  }
  EXPECT_EQ(skips, 2);  // slices 2 and 3 (onto 0 and 1)
  const RegistrationEvaluation ev = evaluateRegistration(s_truth, reg, false);
  for (const auto& s : ev.vessels[0].variants)
    if (s.variant == "regional") {
      EXPECT_LE(s.treMedian, 2.0);
    }
  const StackRegistration back = registrationFromJson(transformsToJson(reg, p), reportToJson(reg), "test");
  ASSERT_EQ(back.pairs.size(), reg.pairs.size());
  for (size_t i = 0; i < reg.pairs.size(); ++i) {
    ASSERT_EQ(back.pairs[i].stack.size(), 1u);
    EXPECT_EQ(back.pairs[i].stack[0].skipFixed, reg.pairs[i].stack[0].skipFixed);
    EXPECT_DOUBLE_EQ(back.pairs[i].stack[0].residualPx, reg.pairs[i].stack[0].residualPx);
    EXPECT_TRUE(back.pairs[i].stack[0].skipToRef.isApprox(reg.pairs[i].stack[0].skipToRef, 1e-12));
  }
}

// With the fine stage on, the skip pairs get the fine stage too and the joint solution keeps the
// placements affine: every pair stays close to it, the fine placements as accurate as the chain's,
// and the regional ones are the chain's own (the solution replaces only the final placements).
TEST_F(StackRegistrarTest, SkipPairsWithTheFineStageSolveAffinePlacements) {
  RegistrationParams chainOnly;
  chainOnly.fine.enabled = true;
  RegistrationParams p = chainOnly;
  p.stack.skipPairs = true;
  const StackRegistration chain = registerStack(files(), {roi(1)}, chainOnly, Progress::none());
  const StackRegistration reg = registerStack(files(), {roi(1)}, p, Progress::none());
  ASSERT_EQ(reg.pairs.size(), 3u);
  int skips = 0;
  for (const PairReport& pair : reg.pairs) {
    ASSERT_EQ(pair.stack.size(), 1u);
    const StackCheck& c = pair.stack[0];
    if (c.skipFixed < 0) continue;
    ++skips;
    EXPECT_EQ(c.skipStatus, StageStatus::Ok);
    EXPECT_EQ(c.skipFineStatus, StageStatus::Ok) << "the skip pair's fine stage, pair " << pair.moving;
    EXPECT_LT(c.residualPx, 3.0) << "pair " << pair.moving;
    EXPECT_LT(c.skipResidualPx, 3.0) << "pair " << pair.moving;
  }
  EXPECT_EQ(skips, 2);
  bool anyAffine = false, solved = false;
  for (size_t i = 0; i < reg.files.size(); ++i) {
    const Eigen::Matrix2d l = reg.finalToRef[0][i].topLeftCorner<2, 2>();
    anyAffine = anyAffine || (l.transpose() * l - Eigen::Matrix2d::Identity()).norm() > 1e-6;
    solved = solved || !reg.finalToRef[0][i].isApprox(chain.finalToRef[0][i], 1e-9);
    EXPECT_TRUE(reg.regionalToRef[0][i].isApprox(chain.regionalToRef[0][i], 1e-9)) << "slice " << i;
  }
  EXPECT_TRUE(anyAffine) << "the solution made the fine placements rigid";
  EXPECT_TRUE(solved) << "the final placements are the chain's: the stack-level solution did not run";
  const StackRegistration back = registrationFromJson(transformsToJson(reg, p), reportToJson(reg), "test");
  ASSERT_EQ(back.pairs.size(), reg.pairs.size());
  for (size_t i = 0; i < reg.pairs.size(); ++i)
    EXPECT_EQ(back.pairs[i].stack.at(0).skipFineStatus, reg.pairs[i].stack[0].skipFineStatus);
  int scored = 0;
  for (const RegistrationEvaluation& ev :
       {evaluateRegistration(s_truth, reg, false), evaluateRegistration(s_truth, chain, false)})
    for (const auto& s : ev.vessels[0].variants)
      if (s.variant == "fine") {
        EXPECT_LE(s.treMedian, 2.0);
        ++scored;
      }
  EXPECT_EQ(scored, 2);
}

// A pair left farther from the joint solution than stack.flagResidualPx is flagged: a note with the
// issue `inconsistent`, the ROI and the pair fall back; pairs within it are not.
TEST_F(StackRegistrarTest, PairsFarFromTheJointSolutionAreFlaggedInconsistent) {
  RegistrationParams p;
  p.stack.skipPairs = true;
  const StackRegistration first = registerStack(files(), {roi(1)}, p, Progress::none());
  double worst = 0;
  for (const PairReport& pair : first.pairs) worst = std::max(worst, pair.stack.at(0).residualPx);
  ASSERT_GT(worst, 0.2) << "an over-determined graph leaves some residual";
  p.stack.flagResidualPx = worst / 2;
  const StackRegistration reg = registerStack(files(), {roi(1)}, p, Progress::none());
  int flagged = 0;
  for (const PairReport& pair : reg.pairs) {
    const bool inconsistent = std::any_of(pair.regional[0].levels.begin(), pair.regional[0].levels.end(),
                                          [](const LevelResult& l) { return l.issue == LevelIssue::Inconsistent; });
    EXPECT_EQ(inconsistent, pair.stack[0].residualPx > p.stack.flagResidualPx) << "pair " << pair.moving;
    if (inconsistent) {
      ++flagged;
      EXPECT_EQ(pair.regional[0].status, StageStatus::Fallback);
      EXPECT_EQ(pair.status, StageStatus::Fallback);
    }
  }
  EXPECT_GE(flagged, 1);
}

// Every pair's box is measured after registration (LocalMisfit). On the tiny stack the boxes are
// aligned: nothing is flagged at the defaults, and the misfit reads back from report.json. With the
// thresholds set below what was measured, exactly the pairs above them are flagged `misaligned`
// (or `deformed` when only two blocks are), fall back, and keep their estimate.
TEST_F(StackRegistrarTest, BoxesStillApartAfterRegistrationAreFlagged) {
  RegistrationParams p;
  const StackRegistration first = registerStack(files(), {roi(1)}, p, Progress::none());
  double median = 0, second = 0;
  for (const PairReport& pair : first.pairs) {
    const LocalMisfit& m = pair.regional.at(0).misfit;
    ASSERT_TRUE(m.known()) << "pair " << pair.moving;
    EXPECT_LT(m.medianPx, p.regional.flagMisfitPx) << "pair " << pair.moving;
    EXPECT_EQ(pair.regional[0].status, StageStatus::Ok) << "pair " << pair.moving;
    if (m.blocks >= 3) median = std::max(median, m.medianPx);  // a median needs 3 blocks (below)
    if (std::isfinite(m.secondPx)) second = std::max(second, m.secondPx);
  }
  const StackRegistration back = registrationFromJson(transformsToJson(first, p), reportToJson(first), "test");
  for (size_t i = 0; i < first.pairs.size(); ++i) {
    EXPECT_NEAR(back.pairs[i].regional[0].misfit.medianPx, first.pairs[i].regional[0].misfit.medianPx, 1e-9);
    EXPECT_EQ(back.pairs[i].regional[0].misfit.blocks, first.pairs[i].regional[0].misfit.blocks);
  }
  ASSERT_GT(median, 0.01);
  p.regional.flagMisfitPx = median * 0.99;
  p.regional.flagDeformationPx = second * 0.99;
  const StackRegistration reg = registerStack(files(), {roi(1)}, p, Progress::none());
  int misaligned = 0;
  for (size_t i = 0; i < reg.pairs.size(); ++i) {
    const PairReport& pair = reg.pairs[i];
    const RegionalResult& rr = pair.regional[0];
    auto has = [&](LevelIssue issue) {
      return std::any_of(rr.levels.begin(), rr.levels.end(), [&](const LevelResult& l) { return l.issue == issue; });
    };
    const bool aboveCentre = rr.misfit.blocks >= 3 && rr.misfit.medianPx > p.regional.flagMisfitPx;
    EXPECT_EQ(has(LevelIssue::Misaligned), aboveCentre) << "pair " << pair.moving;
    EXPECT_EQ(has(LevelIssue::Deformed), !aboveCentre && rr.misfit.secondPx > p.regional.flagDeformationPx);
    misaligned += aboveCentre;
    if (has(LevelIssue::Misaligned) || has(LevelIssue::Deformed)) {
      EXPECT_EQ(rr.status, StageStatus::Fallback);
      EXPECT_EQ(pair.status, StageStatus::Fallback);
    }
    EXPECT_TRUE(reg.regionalToRef[0][i + 1].isApprox(first.regionalToRef[0][i + 1], 1e-9)) << "the estimate is kept";
  }
  EXPECT_GE(misaligned, 1);
}

// The tissue check (TissueCheck.h) runs on every rigid pair: on the tiny stack the boxes follow the
// tissue, nothing is flagged at the defaults and the shifts read back from report.json. With
// tissueCheck.flagShiftPx below the largest shift measured, exactly the pairs above it are flagged
// `tissue-moves`, fall back and keep their estimate. With the fine stage on, the check does not run.
TEST_F(StackRegistrarTest, RigidResultsTheTissueDoesNotFollowAreFlagged) {
  RegistrationParams p;
  const StackRegistration first = registerStack(files(), {roi(1)}, p, Progress::none());
  double largest = 0;
  for (const PairReport& pair : first.pairs) {
    const TissueCheck& c = pair.tissue.at(0);
    ASSERT_EQ(c.status, StageStatus::Ok) << "pair " << pair.moving << ": " << c.message;
    EXPECT_LT(c.shiftPx, p.tissueCheck.flagShiftPx) << "pair " << pair.moving;
    EXPECT_FALSE(c.flagged);
    largest = std::max(largest, c.shiftPx);
  }
  const StackRegistration back = registrationFromJson(transformsToJson(first, p), reportToJson(first), "test");
  for (size_t i = 0; i < first.pairs.size(); ++i) {
    EXPECT_EQ(back.pairs[i].tissue.at(0).status, StageStatus::Ok);
    EXPECT_NEAR(back.pairs[i].tissue[0].shiftPx, first.pairs[i].tissue[0].shiftPx, 1e-9);
  }
  ASSERT_GT(largest, 0.01);
  p.tissueCheck.flagShiftPx = largest * 0.99;
  const StackRegistration reg = registerStack(files(), {roi(1)}, p, Progress::none());
  int flagged = 0;
  for (size_t i = 0; i < reg.pairs.size(); ++i) {
    const PairReport& pair = reg.pairs[i];
    const RegionalResult& rr = pair.regional[0];
    const bool note = std::any_of(rr.levels.begin(), rr.levels.end(),
                                  [](const LevelResult& l) { return l.issue == LevelIssue::TissueMoves; });
    EXPECT_EQ(note, pair.tissue[0].shiftPx > p.tissueCheck.flagShiftPx) << "pair " << pair.moving;
    EXPECT_EQ(note, pair.tissue[0].flagged);
    if (note) {
      EXPECT_EQ(rr.status, StageStatus::Fallback);
      EXPECT_EQ(pair.status, StageStatus::Fallback);
      EXPECT_LE(rr.confidence, 0.05);
    }
    flagged += note;
    EXPECT_TRUE(reg.regionalToRef[0][i + 1].isApprox(first.regionalToRef[0][i + 1], 1e-9)) << "the estimate is kept";
  }
  EXPECT_GE(flagged, 1);
  const StackRegistration flaggedBack = registrationFromJson(transformsToJson(reg, p), reportToJson(reg), "test");
  for (size_t i = 0; i < reg.pairs.size(); ++i)
    EXPECT_EQ(flaggedBack.pairs[i].tissue[0].flagged, reg.pairs[i].tissue[0].flagged);

  p.fine.enabled = true;
  const StackRegistration fine = registerStack(files(), {roi(1)}, p, Progress::none());
  for (const PairReport& pair : fine.pairs) EXPECT_EQ(pair.tissue.at(0).status, StageStatus::Skipped);
}

// A box smaller than regional.minContextPx is registered on a larger context: the report keeps the
// context box (and reads it back), the result is for the drawn box and still accurate.
TEST_F(StackRegistrarTest, SmallBoxIsRegisteredOnAnEnlargedContext) {
  const cv::Rect truthBox = roi(1).box0;
  const cv::Point c(truthBox.x + truthBox.width / 2, truthBox.y + truthBox.height / 2);
  const RoiSpec small{"small", cv::Rect(c.x - 60, c.y - 60, 120, 120)};
  RegistrationParams p;
  const StackRegistration reg = registerStack(files(), {small}, p, Progress::none());
  for (const PairReport& pair : reg.pairs) {
    const cv::Rect& ctx = pair.regional.at(0).context0;
    EXPECT_EQ(ctx.width, p.regional.minContextPx) << "pair " << pair.moving;
    EXPECT_EQ(ctx.height, p.regional.minContextPx);
    EXPECT_TRUE((ctx & small.box0) == small.box0) << "the context holds the box";
  }
  const StackRegistration back = registrationFromJson(transformsToJson(reg, p), reportToJson(reg), "test");
  EXPECT_EQ(back.pairs.at(0).regional.at(0).context0, reg.pairs.at(0).regional.at(0).context0);
  EXPECT_EQ(back.rois.at(0).box0, small.box0);
  const RegistrationEvaluation ev = evaluateRegistration(s_truth, reg, false);
  for (const auto& s : ev.vessels.at(0).variants) {
    if (s.variant == "regional") {
      EXPECT_LE(s.treMedian, 2.5);
    }
  }
  // minContextPx 0: the box as drawn, and nothing in the report.
  p.regional.minContextPx = 0;
  const StackRegistration asDrawn = registerStack(files(), {small}, p, Progress::none());
  EXPECT_EQ(asDrawn.pairs.at(0).regional.at(0).context0.area(), 0);
  EXPECT_FALSE(reportToJson(asDrawn).dump().find("context_box") != std::string::npos);
}

// The stack-level solution runs only over the regional stage's ROI pairs; a setting that has no
// effect is said, not silently dropped (the CLI prints these notes).
TEST(RegistrationParamsNotes, SettingsWithoutEffectAreSaid) {
  RegistrationParams p;
  EXPECT_TRUE(p.notes().empty());
  p.stack.skipPairs = true;
  EXPECT_TRUE(p.notes().empty());
  p.fine.enabled = true;
  EXPECT_TRUE(p.notes().empty());
  p.regionalEnabled = false;
  ASSERT_EQ(p.notes().size(), 1u);
  EXPECT_NE(p.notes()[0].find("regional stage"), std::string::npos) << p.notes()[0];
  p.stack.skipPairs = false;
  EXPECT_TRUE(p.notes().empty());
  // The tissue check, on by default, is noted only when a setting of it was changed.
  p.regionalEnabled = true;
  p.tissueCheck.flagShiftPx = 3;
  ASSERT_EQ(p.notes().size(), 1u);
  EXPECT_NE(p.notes()[0].find("tissueCheck: no effect with the fine stage on"), std::string::npos) << p.notes()[0];
  p.fine.enabled = false;
  EXPECT_TRUE(p.notes().empty());
}
