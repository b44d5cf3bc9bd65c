#include "core/lumen/LumenRegion.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace wsi {
namespace {

// {score < t} of a vessel in pale tissue: the tissue (everything outside the wall ring, r > 40) and
// the pale rim (20 < r < 32) are below the threshold; the wall ring (32..40) and the content disk
// (r < 20, plasma and red cells) are above it.
cv::Mat thresholded() {
  cv::Mat m(200, 200, CV_8UC1, cv::Scalar(255));
  cv::circle(m, {100, 100}, 40, cv::Scalar(0), cv::FILLED);
  cv::circle(m, {100, 100}, 32, cv::Scalar(255), cv::FILLED);
  cv::circle(m, {100, 100}, 20, cv::Scalar(0), cv::FILLED);
  return m;
}

cv::Mat disk(int r, cv::Point c = {100, 100}) {
  cv::Mat m = cv::Mat::zeros(200, 200, CV_8UC1);
  cv::circle(m, c, r, cv::Scalar(255), cv::FILLED);
  return m;
}

RegionRules rules(cv::Point2d seed) {
  RegionRules r;
  r.seed = seed;
  r.minArea = 50;
  r.maxArea = 0.5 * 200 * 200;
  r.maxSeedDistance = 40;
  return r;
}

TEST(LumenRegion, TheRimWithWhatItEnclosesNotTheTissueWithTheWall) {
  // Seed on the content: the innermost region enclosing it is the rim, filled (rim + content).
  // Filling holes over the whole image instead would fill the wall ring, which the tissue
  // encloses, and return the whole ROI.
  const std::optional<LumenRegion> r = chooseRegion(thresholded(), rules({100, 100}));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->how, "seed");
  EXPECT_EQ(cv::countNonZero(r->mask ^ disk(32)), 0);
  // Seed on the rim: the same.
  EXPECT_EQ(cv::countNonZero(chooseRegion(thresholded(), rules({100, 74}))->mask ^ disk(32)), 0);
}

TEST(LumenRegion, SeedInALeakGivesNothingAndOnTheWallTheNearest) {
  // The wall broken: rim and tissue are one region, larger than maxArea.
  cv::Mat leaky = thresholded();
  cv::rectangle(leaky, cv::Rect(125, 95, 20, 10), cv::Scalar(255), cv::FILLED);
  EXPECT_FALSE(chooseRegion(leaky, rules({100, 100})));
  // On the wall (in no region): the nearest region within reach, here the rim.
  const std::optional<LumenRegion> n = chooseRegion(thresholded(), rules({100, 136}));
  ASSERT_TRUE(n);
  EXPECT_EQ(n->how, "nearest");
  EXPECT_EQ(cv::countNonZero(n->mask ^ disk(32)), 0);
  RegionRules far = rules({100, 136});
  far.maxSeedDistance = 2;
  EXPECT_FALSE(chooseRegion(thresholded(), far));
}

TEST(LumenRegion, ThePriorWinsOverTheSeed) {
  cv::Mat two = thresholded();
  cv::circle(two, {30, 30}, 14, cv::Scalar(0), cv::FILLED);  // a second pale region, walled off
  cv::circle(two, {30, 30}, 12, cv::Scalar(255), cv::FILLED);
  RegionRules r = rules({100, 100});
  r.prior = disk(11, {31, 31});
  r.priorArea = cv::countNonZero(r.prior);
  const std::optional<LumenRegion> o = chooseRegion(two, r);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->how, "overlap");
  EXPECT_EQ(o->mask.at<uchar>(30, 30), 255);
  EXPECT_EQ(o->mask.at<uchar>(100, 100), 0);
  r.minOverlap = 0.99;  // too little overlap: back to the seed
  EXPECT_EQ(chooseRegion(two, r)->how, "seed");
}

TEST(LumenRegion, ALumenThatMovedAwayFromTheSeedIsFollowedOutOfALeak) {
  // A tilted vessel: its lumen (r 14) lies 65 px from where the neighbour's was, and the seed —
  // deep in the neighbour's lumen — lands on the pale tissue beside it, one region far larger
  // than the prior. The region of the prior's size nearest the seed is the lumen.
  cv::Mat m = cv::Mat::zeros(200, 200, CV_8UC1);
  cv::rectangle(m, cv::Rect(60, 60, 80, 80), cv::Scalar(255), cv::FILLED);  // pale tissue (6400 px)
  cv::circle(m, {100, 35}, 14, cv::Scalar(255), cv::FILLED);                // the lumen, walled off
  RegionRules r = rules({100, 100});
  r.maxArea = 20000;
  r.maxSeedDistance = 60;
  r.prior = disk(14, {100, 100});
  r.priorArea = cv::countNonZero(r.prior);
  r.minOverlap = 0.99;  // the tissue overlaps the prior; too little to follow it
  const std::optional<LumenRegion> o = chooseRegion(m, r);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->how, "moved");
  EXPECT_EQ(cv::countNonZero(o->mask ^ disk(14, {100, 35})), 0);
  // Without a prior, the seed's region (the tissue) as before.
  RegionRules none = r;
  none.prior = cv::Mat();
  none.priorArea = 0;
  EXPECT_EQ(chooseRegion(m, none)->how, "seed");
  // A seed region that only grew (within priorAreaRatio² x the prior's area) is still the lumen.
  r.prior = disk(24, {100, 100});  // 1810 px: the tissue is 3.5 x that
  r.priorArea = cv::countNonZero(r.prior);
  EXPECT_EQ(chooseRegion(m, r)->how, "seed");
}

}  // namespace
}  // namespace wsi
