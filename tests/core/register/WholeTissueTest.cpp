#include "core/register/WholeTissue.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "tests/core/preprocess/SyntheticTissue.h"

namespace wsi {
namespace {

constexpr double kDs = 4.0;  // level-0 px per analysis px in these tests
const cv::Size kSize(512, 512);

double wrapDeg(double a) { return std::remainder(a, 360.0); }

struct Pair {
  PreparedSlice fixed, moving;
  Transform truth;  // moving -> fixed, level 0
};

// Fixed tissue at the centre; the moving slice is the same tissue moved by a rotation of `deg`
// about the centre and (tx, ty) analysis px, then resampled by `scale` (different analysis
// downsample), each with its own noise.
Pair makePair(double deg, double tx, double ty, const WholeTissueParams& params, double scale = 1.0) {
  const cv::Mat clean = test::drawTissue(kSize, {256, 256}, 64, 11);
  const Transform fixedToMoving = rigidAbout(deg * M_PI / 180, 256, 256, tx, ty);
  Transform s = Transform::Identity();
  s(0, 0) = s(1, 1) = scale;
  cv::Mat fixed = clean.clone(), moving = test::warpRgb(clean, s * fixedToMoving, kSize);
  test::addNoise(fixed, 8, 1);
  test::addNoise(moving, 8, 2);
  Pair p;
  const cv::Size level0(int(kSize.width * kDs), int(kSize.height * kDs));
  p.fixed = prepareImage(fixed, kDs, level0, params, Progress::none());
  p.moving = prepareImage(moving, kDs / scale, level0, params, Progress::none());
  p.truth = levelToLevel0(fixedToMoving.inverse(), kDs);
  return p;
}

// Largest error over tissue points, in analysis px of the fixed slice.
double pointErrorPx(const Transform& got, const Transform& truth) {
  double worst = 0;
  for (cv::Point2d p : {cv::Point2d(256, 256), cv::Point2d(190, 200), cv::Point2d(320, 310), cv::Point2d(200, 330)}) {
    const cv::Point2d q = p * kDs;
    worst = std::max(worst, cv::norm(apply(got, q) - apply(truth, q)) / kDs);
  }
  return worst;
}

void expectRecovered(double deg, double tx, double ty, const WholeTissueParams& params, double scale = 1.0) {
  const Pair p = makePair(deg, tx, ty, params, scale);
  ASSERT_EQ(p.fixed.status, StageStatus::Ok) << p.fixed.message;
  ASSERT_EQ(p.moving.status, StageStatus::Ok) << p.moving.message;
  const WholeTissueResult r = alignWholeTissue(p.fixed, p.moving, params, Progress::none());
  ASSERT_EQ(r.status, StageStatus::Ok) << r.message;
  const double angleErr = std::abs(wrapDeg(r.angleDeg - rotationAngle(p.truth) * 180 / M_PI));
  const double pxErr = pointErrorPx(r.movingToFixed, p.truth);
  std::printf(
      "  whole-tissue %s %+7.1f deg (%+5.0f,%+5.0f) x%.2f: angle err %.3f deg, point err %.2f px, "
      "cost %.3f, confidence %.2f, %.0f ms\n",
      toString(params.segment.method), deg, tx, ty, scale, angleErr, pxErr, r.ssd, r.confidence, r.seconds * 1e3);
  EXPECT_LT(angleErr, 1.0) << "angle " << deg;
  EXPECT_LT(pxErr, 2.0) << "angle " << deg << " shift " << tx << "," << ty;
  EXPECT_GT(r.confidence, 0.0);
  EXPECT_LE(r.confidence, 1.0);
}

TEST(WholeTissue, RecoversAnyRotationAndLargeShiftMumfordShah) {
  const WholeTissueParams params;
  expectRecovered(-170, 150, -60, params);
  expectRecovered(-95, -120, 140, params);
  expectRecovered(37, 60, 150, params);
  expectRecovered(150, -160, -100, params);
}

TEST(WholeTissue, RecoversWithKMeansSegmentation) {
  WholeTissueParams params;
  params.segment.method = SegmentMethod::KMeans;
  expectRecovered(-95, -120, 140, params);
  expectRecovered(150, 160, 30, params);
}

TEST(WholeTissue, RecoversAcrossDifferentAnalysisDownsamples) {
  expectRecovered(72, 40, -90, WholeTissueParams{}, 0.75);
}

TEST(WholeTissue, NoTissueIsFailedStatus) {
  const WholeTissueParams params;
  const Pair p = makePair(10, 0, 0, params);
  const cv::Mat blank(kSize, CV_8UC3, cv::Scalar(245, 245, 245));
  const PreparedSlice empty = prepareImage(blank, kDs, {2048, 2048}, params, Progress::none());
  EXPECT_EQ(empty.status, StageStatus::Failed);
  const WholeTissueResult a = alignWholeTissue(p.fixed, empty, params, Progress::none());
  EXPECT_EQ(a.status, StageStatus::Failed);
  EXPECT_NE(a.message.find("moving"), std::string::npos);
  EXPECT_EQ(alignWholeTissue(empty, p.moving, params, Progress::none()).status, StageStatus::Failed);
}

TEST(WholeTissue, CancelStopsTheSearch) {
  const WholeTissueParams params;
  const Pair p = makePair(30, 10, 10, params);
  CancelToken token;
  token.cancel();
  Progress progress(nullptr, &token);
  EXPECT_THROW(alignWholeTissue(p.fixed, p.moving, params, progress), Cancelled);
}

TEST(WholeTissue, CancelFromAnotherThreadStopsWithinASecond) {
  WholeTissueParams params;
  params.search.refineMaxSide = 0;  // the slowest setting: every refinement at the analysis size
  params.search.coarseAngleStepDeg = 1;
  const Pair p = makePair(30, 10, 10, params);
  CancelToken token;
  Progress progress(nullptr, &token);
  std::chrono::steady_clock::time_point cancelledAt;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    cancelledAt = std::chrono::steady_clock::now();
    token.cancel();
  });
  EXPECT_THROW(alignWholeTissue(p.fixed, p.moving, params, progress), Cancelled);
  const auto stopped = std::chrono::steady_clock::now();
  canceller.join();
  EXPECT_LT(std::chrono::duration<double>(stopped - cancelledAt).count(), 1.0);
}

TEST(WholeTissueParams, RoundTripAndRejectBadValues) {
  WholeTissueParams p;
  p.analysisMaxSide = 768;
  p.segment.method = SegmentMethod::KMeans;
  p.search.coarseAngleStepDeg = 4;
  const WholeTissueParams q = paramsFromJson<WholeTissueParams>(Json(p), "test");
  EXPECT_EQ(Json(q), Json(p));
  EXPECT_EQ(q.search.coarseAngleStepDeg, 4);
  const Json partial = Json::parse(R"({"preprocess": {"sigmaPx": -1}, "search": {"fineAngleStepDeg": 0}})");
  try {
    paramsFromJson<WholeTissueParams>(partial, "params.json");
    FAIL() << "bad values accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("preprocess.sigmaPx: must be > 0, got -1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("search.fineAngleStepDeg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("params.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace wsi
