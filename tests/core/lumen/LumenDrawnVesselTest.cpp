// A drawn real-looking vessel: liver-like tissue texture, a ragged stained wall, a pale rim and
// lumen content (plasma, red cells, one against the wall) inside. The lumen is what the wall
// encloses, whatever the seed lies on; a gap in the wall into glass is flagged as a leak.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/lumen/LumenSegmenter.h"
#include "core/metrics/Dice.h"

namespace wsi {
namespace {

constexpr double kPi = 3.14159265358979323846;
const cv::Point2d kCentre(100, 100);

// Pale pink with dense short dark-red strokes (the texture of the Paknezhad liver at level 0). RGB.
cv::Mat tissue(cv::Size size, uint64 seed) {
  cv::RNG rng(seed);
  cv::Mat rgb(size, CV_8UC3, cv::Scalar(238, 218, 226));
  for (int i = 0; i < int(size.area()) / 10; ++i) {
    const cv::Point a(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Point b = a + cv::Point(rng.uniform(-3, 4), rng.uniform(-3, 4));
    cv::line(rgb, a, b, cv::Scalar(rng.uniform(120, 190), rng.uniform(40, 90), rng.uniform(60, 110)), 1);
  }
  return rgb;
}

// A closed outline around the centre: radius r0 modulated (ragged), scaled by `s`, shifted by `shift`.
std::vector<cv::Point> outline(double r0, double s = 1.0, cv::Point2d shift = {0, 0}) {
  std::vector<cv::Point> pts;
  for (int i = 0; i < 180; ++i) {
    const double a = 2 * kPi * i / 180;
    const double r = s * (r0 + 3 * std::sin(5 * a) + 1.5 * std::sin(11 * a + 1));
    pts.emplace_back(int(std::lround(kCentre.x + shift.x + r * std::cos(a) * 1.15)),
                     int(std::lround(kCentre.y + shift.y + r * std::sin(a) * 0.9)));
  }
  return pts;
}

// The vessel drawn into `rgb`; returns the truth lumen (the wall's inside). With `touching`, the
// plasma lies against the wall on the left (the pale rim does not enclose it, as in real vessels).
cv::Mat drawVessel(cv::Mat& rgb, uint64 seed, bool touching = false) {
  cv::RNG rng(seed);
  cv::fillPoly(rgb, std::vector<std::vector<cv::Point>>{outline(46)}, cv::Scalar(214, 96, 150));
  for (int i = 0; i < 40; ++i) {  // nuclei in the wall
    const double a = rng.uniform(0.0, 2 * kPi), r = rng.uniform(38.0, 48.0);
    cv::circle(rgb, cv::Point(int(kCentre.x + 1.15 * r * std::cos(a)), int(kCentre.y + 0.9 * r * std::sin(a))), 2,
               cv::Scalar(110, 60, 140), cv::FILLED);
  }
  const std::vector<std::vector<cv::Point>> inner = {outline(36)};
  cv::fillPoly(rgb, inner, cv::Scalar(246, 244, 245));                                       // pale rim
  cv::Mat truth = cv::Mat::zeros(rgb.size(), CV_8UC1), plasma = truth.clone();
  cv::fillPoly(truth, inner, cv::Scalar(255));
  cv::fillPoly(plasma, std::vector<std::vector<cv::Point>>{touching ? outline(36, 0.9, {-8, 1}) : outline(36, 0.8, {4, 3})},
               cv::Scalar(255));
  rgb.setTo(cv::Scalar(226, 204, 188), plasma & truth);  // inside the wall only
  for (const cv::Point c : {cv::Point(95, 95), cv::Point(112, 104), cv::Point(88, 110), cv::Point(137, 100)})
    cv::circle(rgb, c, 4, cv::Scalar(196, 52, 62), cv::FILLED);  // red cells; the last one against the wall
  return truth;
}

TEST(LumenDrawnVessel, SeedOnContentGivesTheWallsInside) {
  for (uint64 seed : {1u, 2u, 3u, 4u}) {
    cv::Mat rgb = tissue({200, 200}, seed);
    const cv::Mat truth = drawVessel(rgb, seed, seed == 4);
    // Seeds on the plasma, on a red cell and on the pale rim (seed 4: plasma there): the same lumen.
    for (const cv::Point2d s : {cv::Point2d(100, 100), cv::Point2d(95, 95), cv::Point2d(100, 72)}) {
      ASSERT_EQ(truth.at<uchar>(cv::Point(s)), 255);
      const SectionLumen r = segmentSection(rgb, s, cv::Mat(), LumenParams{});
      ASSERT_FALSE(r.mask.empty()) << r.report.text();
      const double d = dice(r.mask, truth);
      std::cout << "[ measured ] drawn vessel " << seed << ", seed " << s << ": Dice " << d << " (" << r.report.text()
                << ")\n";
      EXPECT_GE(d, 0.92);
      EXPECT_EQ(r.report.status, LumenStatus::Ok) << r.report.text();
      EXPECT_EQ(r.mask.at<uchar>(104, 112), 255);  // a red cell inside
      EXPECT_EQ(r.mask.at<uchar>(100, 137), 255);  // the red cell against the wall
      EXPECT_EQ(r.mask.at<uchar>(100, 65), 255);   // the plasma against the wall (seed 4), else the rim
    }
  }
}

TEST(LumenDrawnVessel, GapInTheWallIntoGlassIsFlaggedAsALeak) {
  cv::Mat rgb = tissue({200, 200}, 7);
  const cv::Mat truth = drawVessel(rgb, 7);
  const cv::Scalar glass(247, 246, 247);
  rgb(cv::Rect(165, 0, 35, 200)).setTo(glass);                              // glass along the right side
  cv::rectangle(rgb, cv::Rect(120, 88, 50, 24), glass, cv::FILLED);         // the gap, wide open
  const SectionLumen r = segmentSection(rgb, {100, 100}, cv::Mat(), LumenParams{});
  std::cout << "[ measured ] leaking vessel: " << r.report.text() << ", Dice against the wall's inside "
            << (r.mask.empty() ? 0.0 : dice(r.mask, truth)) << "\n";
  ASSERT_FALSE(r.mask.empty());
  EXPECT_EQ(r.report.status, LumenStatus::Flagged) << r.report.text();
  ASSERT_FALSE(r.report.flags.empty());
  EXPECT_NE(r.report.flags[0].find("leak"), std::string::npos) << r.report.flags[0];
  // A narrow crack (3 px) is cut by the opening: no leak.
  cv::Mat cracked = tissue({200, 200}, 7);
  const cv::Mat truth2 = drawVessel(cracked, 7);
  cracked(cv::Rect(165, 0, 35, 200)).setTo(glass);
  cv::rectangle(cracked, cv::Rect(125, 99, 45, 2), glass, cv::FILLED);
  const SectionLumen c = segmentSection(cracked, {100, 100}, cv::Mat(), LumenParams{});
  EXPECT_EQ(c.report.status, LumenStatus::Ok) << c.report.text();
  EXPECT_GE(dice(c.mask, truth2), 0.9);
}


LumenSectionReport withArea(double area) {
  LumenSectionReport r;
  r.status = LumenStatus::Ok;
  r.how = "seed";
  r.shape = {area, 0.95, 0.0, 1.0};
  return r;
}

TEST(LumenReport, AreaFarFromTheNeighboursIsFlaggedAndOnlyThere) {
  std::vector<LumenSectionReport> s = {withArea(1000), withArea(1100), withArea(5000), withArea(1050), withArea(990)};
  s.push_back({});  // no mask: left alone
  flagSections(s, FlagLimits{});
  for (size_t k = 0; k < s.size(); ++k) std::cout << "section " << k + 1 << ": " << s[k].text() << "\n";
  EXPECT_EQ(s[2].status, LumenStatus::Flagged);
  EXPECT_NE(s[2].text().find("area 4.76 x its neighbours'"), std::string::npos) << s[2].text();
  for (size_t k : {0u, 1u, 3u, 4u}) EXPECT_EQ(s[k].status, LumenStatus::Ok) << k;
  EXPECT_EQ(s[5].status, LumenStatus::None);
  EXPECT_EQ(flaggedCount(s), 1);
  // Flags are recomputed, not accumulated; a shape flag comes with its reason.
  s[2].shape.area = 1020;
  s[0].shape.solidity = 0.4;
  s[4].shape.borderFraction = 0.3;
  flagSections(s, FlagLimits{});
  EXPECT_EQ(s[2].status, LumenStatus::Ok) << s[2].text();
  EXPECT_EQ(s[0].flags, std::vector<std::string>{"ragged: solidity 0.40"});
  EXPECT_EQ(s[4].flags, std::vector<std::string>{"leak: on the ROI border along 30% of its outline"});
  // Two sections only: the pair disagrees, both are flagged (which one leaks is not known).
  std::vector<LumenSectionReport> two = {withArea(1000), withArea(3000)};
  flagSections(two, FlagLimits{});
  EXPECT_EQ(flaggedCount(two), 2);
  EXPECT_EQ(two[0].toJson()["status"], "flagged");
  EXPECT_DOUBLE_EQ(two[0].toJson()["area_px"].get<double>(), 1000);
}

}  // namespace
}  // namespace wsi
