// A drawn real-looking vessel in the colours of the Paknezhad pair: liver-like tissue texture, a
// ragged stained wall that is thin and broken (2 px) at the top right, a pale rim and lumen content
// (plasma, in one case against the wall; specks; red cells, one against the wall). The lumen is what
// the wall encloses, whatever the seed lies on (the earlier bright-component segmenter scored Dice
// 0.67–0.93 here: it leaks through the breaks); a gap in the wall into glass is flagged as a leak.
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

// Colours sampled from the Paknezhad pair (slice1/2, ROI 580,700,180,200), RGB: the liver's pale
// gaps and red-brown strokes, the pink wall, the white rim and the beige plasma — which is no
// brighter than the tissue's gaps and about as dense as the blurred tissue.
const cv::Scalar kGap(229, 220, 223), kWall(205, 160, 170), kNucleus(150, 100, 150), kRim(232, 232, 232),
    kPlasma(223, 217, 210), kRedCell(190, 70, 80);

// Liver-like tissue: pale gaps crossed by dense short strokes.
cv::Mat tissue(cv::Size size, uint64 seed) {
  cv::RNG rng(seed);
  cv::Mat rgb(size, CV_8UC3, kGap);
  for (int i = 0; i < int(size.area()) / 10; ++i) {
    const cv::Point a(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Point b = a + cv::Point(rng.uniform(-3, 4), rng.uniform(-3, 4));
    cv::line(rgb, a, b, cv::Scalar(rng.uniform(160, 190), rng.uniform(105, 130), rng.uniform(110, 135)), 1);
  }
  return rgb;
}

// What the scanner and the registration's resampling do: a slight blur and noise.
void scan(cv::Mat& rgb, uint64 seed) {
  cv::GaussianBlur(rgb, rgb, cv::Size(), 0.6);
  cv::Mat noise(rgb.size(), CV_16SC3);
  cv::RNG(seed).fill(noise, cv::RNG::NORMAL, 0, 3);
  cv::Mat wide;
  rgb.convertTo(wide, CV_16SC3);
  wide += noise;
  wide.convertTo(rgb, CV_8UC3);
}

// A closed outline around the centre: radius r0 modulated (ragged), scaled by `s`, shifted by
// `shift`; `thin` (> 0) replaces r0 by it between −70° and −20° (a thin stretch of wall).
std::vector<cv::Point> outline(double r0, double s = 1.0, cv::Point2d shift = {0, 0}, double thin = 0) {
  std::vector<cv::Point> pts;
  for (int i = 0; i < 180; ++i) {
    const double a = 2 * kPi * i / 180, deg = i * 2.0 > 180 ? i * 2.0 - 360 : i * 2.0;
    const double base = thin > 0 && deg > -70 && deg < -20 ? thin : r0;
    const double r = s * (base + 3 * std::sin(5 * a) + 1.5 * std::sin(11 * a + 1));
    pts.emplace_back(int(std::lround(kCentre.x + shift.x + r * std::cos(a) * 1.15)),
                     int(std::lround(kCentre.y + shift.y + r * std::sin(a) * 0.9)));
  }
  return pts;
}

// The vessel drawn into `rgb`; returns the truth lumen (the wall's inside). With `touching`, the
// plasma lies against the wall on the left (the pale rim does not enclose it, as in real vessels).
cv::Mat drawVessel(cv::Mat& rgb, uint64 seed, bool touching = false) {
  cv::RNG rng(seed);
  // The wall: thick, but thin (about 2 px) at the top right, with two 2 px breaks there through
  // which the tissue's pale gaps reach the rim (what made the bright-component segmenter leak).
  cv::fillPoly(rgb, std::vector<std::vector<cv::Point>>{outline(46, 1.0, {0, 0}, 38)}, kWall);
  for (int i = 0; i < 40; ++i) {  // nuclei in the wall
    const double a = rng.uniform(0.0, 2 * kPi), r = rng.uniform(38.0, 48.0);
    cv::circle(rgb, cv::Point(int(kCentre.x + 1.15 * r * std::cos(a)), int(kCentre.y + 0.9 * r * std::sin(a))), 2,
               kNucleus, cv::FILLED);
  }
  const std::vector<std::vector<cv::Point>> inner = {outline(36)};
  for (const double deg : {-55.0, -35.0}) {
    const double a = deg * kPi / 180;
    const cv::Point2d dir(1.15 * std::cos(a), 0.9 * std::sin(a));
    cv::line(rgb, cv::Point(kCentre + 30 * dir), cv::Point(kCentre + 48 * dir), kGap, 2);
  }
  cv::fillPoly(rgb, inner, kRim);
  cv::Mat truth = cv::Mat::zeros(rgb.size(), CV_8UC1), plasma = truth.clone();
  cv::fillPoly(truth, inner, cv::Scalar(255));
  const std::vector<cv::Point> content = touching ? outline(36, 0.9, {-8, 1}) : outline(36, 0.8, {4, 3});
  cv::fillPoly(plasma, std::vector<std::vector<cv::Point>>{content}, cv::Scalar(255));
  rgb.setTo(kPlasma, plasma & truth);  // inside the wall only
  for (int i = 0; i < 60; ++i) {       // debris specks in the plasma
    const cv::Point p(rng.uniform(60, 140), rng.uniform(70, 130));
    if (plasma.at<uchar>(p) && truth.at<uchar>(p)) cv::circle(rgb, p, 1, cv::Scalar(200, 180, 170), cv::FILLED);
  }
  for (const cv::Point c : {cv::Point(95, 95), cv::Point(112, 104), cv::Point(88, 110), cv::Point(137, 100)})
    cv::circle(rgb, c, 4, kRedCell, cv::FILLED);  // red cells; the last one against the wall
  scan(rgb, seed);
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
  const cv::Scalar glass(240, 240, 240);
  rgb(cv::Rect(165, 0, 35, 200)).setTo(glass);                       // glass along the right side
  cv::rectangle(rgb, cv::Rect(120, 88, 50, 24), glass, cv::FILLED);  // the gap, wide open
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
  // A wall the stain barely shows (a nuclear stain): flagged only when the area disagrees as well.
  std::vector<LumenSectionReport> weak = {withArea(1000), withArea(1000), withArea(780), withArea(1000),
                                          withArea(1000)};
  for (auto& r : weak) r.contrast = 0.6;
  weak[2].contrast = 0.15;
  flagSections(weak, FlagLimits{});
  EXPECT_EQ(weak[2].flags, std::vector<std::string>{
                               "weak wall (contrast 0.15, its neighbours' 0.60) and area 0.78 x its neighbours'"});
  EXPECT_EQ(flaggedCount(weak), 1);
  weak[2].shape.area = 950;  // the same weak wall, the area agrees: not flagged
  flagSections(weak, FlagLimits{});
  EXPECT_EQ(flaggedCount(weak), 0);
  // Two sections only: the pair disagrees, both are flagged (which one leaks is not known).
  std::vector<LumenSectionReport> two = {withArea(1000), withArea(3000)};
  flagSections(two, FlagLimits{});
  EXPECT_EQ(flaggedCount(two), 2);
  EXPECT_EQ(two[0].toJson()["status"], "flagged");
  EXPECT_DOUBLE_EQ(two[0].toJson()["area_px"].get<double>(), 1000);
}

}  // namespace
}  // namespace wsi
