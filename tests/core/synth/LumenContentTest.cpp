// Lumens with content (plasma, red cells, leukocytes) and ragged walls: the content stays inside the
// true lumen, changes its colour, and never changes the ground-truth masks.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/synth/StackGenerator.h"

namespace wsi {
namespace {

SynthParams withContent(double content, const std::vector<std::string>& stains = {"he"}) {
  SynthParams p = synthPreset("tiny");
  p.seed = 3;
  p.sections = 2;
  p.stains = stains;
  p.lumenContent = content;
  return p;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

cv::Mat wholeSection(const SynthParams& p, int section) {
  return renderSynthRegion(p, section, cv::Rect(0, 0, p.width, p.height));
}

// Per vessel, its lumen mask placed in the whole section.
std::vector<cv::Mat> placed(const SynthParams& p, const std::vector<SynthVesselMask>& masks) {
  std::vector<cv::Mat> out;
  for (const SynthVesselMask& m : masks) {
    out.push_back(cv::Mat::zeros(p.height, p.width, CV_8U));
    m.mask.copyTo(out.back()(cv::Rect(m.offset, m.mask.size())));
  }
  return out;
}

cv::Mat od(const cv::Mat& rgb) {
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3, 1 / 255.0);
  cv::max(f, 1 / 255.0, f);
  cv::log(f, f);
  return f * (-1 / std::log(10.f));
}

}  // namespace

TEST(LumenContent, StaysInsideTheTrueLumenAndChangesItsColour) {
  const SynthParams empty = withContent(0), full = withContent(1);
  std::vector<std::vector<SynthVesselMask>> me, mf;
  const Json ge = synthGroundTruth(empty, &me), gf = synthGroundTruth(full, &mf);
  for (int s = 0; s < full.sections; ++s) {
    ASSERT_EQ(me[s].size(), mf[s].size());
    const std::vector<cv::Mat> lumens = placed(full, mf[s]);
    cv::Mat all = cv::Mat::zeros(full.height, full.width, CV_8U);
    for (size_t v = 0; v < lumens.size(); ++v) {
      EXPECT_TRUE(sameBytes(me[s][v].mask, mf[s][v].mask)) << "content changed the mask of section " << s << " v" << v;
      all |= lumens[v];
    }
    cv::Mat diff;
    cv::absdiff(wholeSection(empty, s), wholeSection(full, s), diff);
    cv::Mat changed;
    cv::cvtColor(diff, changed, cv::COLOR_RGB2GRAY);
    changed = changed > 0;
    EXPECT_EQ(cv::countNonZero(changed & ~all), 0) << "content outside the lumens, section " << s;
    EXPECT_GT(cv::countNonZero(changed), 500) << "no content drawn, section " << s;
    const cv::Mat rgbE = wholeSection(empty, s), rgbF = wholeSection(full, s);
    cv::Mat greyE, greyF;
    cv::cvtColor(rgbE, greyE, cv::COLOR_RGB2GRAY);
    cv::cvtColor(rgbF, greyF, cv::COLOR_RGB2GRAY);
    for (size_t v = 0; v < lumens.size(); ++v) {
      const Json& jv = gf["sections"][s]["vessels"][v];
      const double fraction = jv["content_fraction"].get<double>();
      EXPECT_EQ(ge["sections"][s]["vessels"][v]["content_px"].get<int>(), 0);
      EXPECT_GT(fraction, 0.1) << "section " << s << " " << jv["id"];
      EXPECT_LE(jv["content_px"].get<int>(), jv["lumen_area_px"].get<int>());
      const double darker = cv::mean(greyE, lumens[v])[0] - cv::mean(greyF, lumens[v])[0];
      EXPECT_GT(darker, 40 * fraction) << "the content hardly shows, section " << s << " " << jv["id"];
    }
  }
}

TEST(LumenContent, RedCellsAreRedInHeAndOrangeBrownInIhc) {
  // Red cells absorb green most in H&E (eosin) and blue most in IHC (unstained haemoglobin).
  auto darkestContent = [](const std::string& stain) {
    SynthParams p = withContent(1, {stain});
    p.redCellDensity = 0.9;
    std::vector<std::vector<SynthVesselMask>> masks;
    synthGroundTruth(p, &masks);
    cv::Mat all = cv::Mat::zeros(p.height, p.width, CV_8U);
    for (const cv::Mat& m : placed(p, masks[1])) all |= m;
    const cv::Mat o = od(wholeSection(p, 1));
    std::vector<cv::Vec3f> px;
    for (int y = 0; y < o.rows; ++y)
      for (int x = 0; x < o.cols; ++x)
        if (all.at<uint8_t>(y, x)) px.push_back(o.at<cv::Vec3f>(y, x));
    std::sort(px.begin(), px.end(),
              [](const cv::Vec3f& a, const cv::Vec3f& b) { return a[0] + a[1] + a[2] > b[0] + b[1] + b[2]; });
    cv::Vec3f mean(0, 0, 0);
    const size_t n = std::max<size_t>(1, px.size() / 10);
    for (size_t i = 0; i < n && i < px.size(); ++i) mean += px[i] / float(n);
    return mean;  // OD (R, G, B) of the darkest tenth of the lumens: the red cells
  };
  const cv::Vec3f he = darkestContent("he"), ihc = darkestContent("cd31");
  EXPECT_GT(he[1], 1.5f * he[0]) << "H&E red cells must absorb green: " << he;
  EXPECT_GT(he[1], 0.25f) << he;
  EXPECT_GT(ihc[2], 1.5f * ihc[0]) << "IHC red cells must absorb blue most: " << ihc;
  EXPECT_GT(ihc[2], ihc[1]) << ihc;
  EXPECT_GT(ihc[2], 0.2f) << ihc;
}

TEST(LumenContent, GeometryAndMasksDoNotDependOnStainsOrContent) {
  const SynthParams a = withContent(0, {"combined"}), b = withContent(1, {"cd31-sma", "he", "nuclear"});
  std::vector<std::vector<SynthVesselMask>> ma, mb;
  const Json ga = synthGroundTruth(a, &ma), gb = synthGroundTruth(b, &mb);
  for (int s = 0; s < a.sections; ++s) {
    EXPECT_EQ(ga["sections"][s]["block_to_section"], gb["sections"][s]["block_to_section"]);
    EXPECT_EQ(ga["sections"][s]["artefacts"], gb["sections"][s]["artefacts"]);
    ASSERT_EQ(ma[s].size(), mb[s].size());
    for (size_t v = 0; v < ma[s].size(); ++v) {
      EXPECT_TRUE(sameBytes(ma[s][v].mask, mb[s][v].mask));
      EXPECT_EQ(ma[s][v].offset, mb[s][v].offset);
    }
    EXPECT_EQ(gb["sections"][s]["stain"]["protocol"], b.stains[size_t(s) % b.stains.size()]);
  }
  EXPECT_EQ(gb["stains"], Json(b.stains));
}

TEST(LumenContent, DeterministicForASeed) {
  SynthParams p = synthPreset("multistain");
  p.width = p.height = 1024;
  p.sections = 3;
  const cv::Rect r(200, 200, 600, 600);
  for (int s = 0; s < p.sections; ++s) EXPECT_TRUE(sameBytes(renderSynthRegion(p, s, r), renderSynthRegion(p, s, r)));
  SynthParams q = p;
  q.seed = 2;
  EXPECT_FALSE(sameBytes(renderSynthRegion(p, 1, r), renderSynthRegion(q, 1, r)));
  EXPECT_EQ(synthGroundTruth(p).dump(), synthGroundTruth(p).dump());
}

TEST(LumenContent, RaggedWallsRoughenTheLumenEdgeAndTheMaskFollows) {
  // The lumen edge is rougher (longer outline for its hull) with wallRaggedness, and the mask is
  // still where the image's lumen is: bright in an empty lumen.
  auto roughness = [](double ragged) {
    SynthParams p = withContent(0);
    p.wallRaggedness = ragged;
    std::vector<std::vector<SynthVesselMask>> masks;
    synthGroundTruth(p, &masks);
    double sum = 0;
    for (const SynthVesselMask& m : masks[1]) {
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(m.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
      size_t big = 0;
      for (size_t i = 0; i < contours.size(); ++i)
        if (contours[i].size() > contours[big].size()) big = i;
      std::vector<cv::Point> hull;
      cv::convexHull(contours[big], hull);
      sum += cv::arcLength(contours[big], true) / cv::arcLength(hull, true);
      cv::Mat grey;
      cv::cvtColor(renderSynthRegion(p, 1, cv::Rect(m.offset, m.mask.size())), grey, cv::COLOR_RGB2GRAY);
      EXPECT_GT(cv::mean(grey, m.mask)[0], 215.0) << "ragged " << ragged;
    }
    return sum / masks[1].size();
  };
  const double smooth = roughness(0), ragged = roughness(0.15);
  EXPECT_GT(ragged, smooth + 0.03) << smooth << " vs " << ragged;
}

}  // namespace wsi
