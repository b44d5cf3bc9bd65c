// The stain protocols really stain different structures: the same section of the same tissue is
// rendered under each protocol (a stack's geometry does not depend on its stains) and unmixed with the
// stain vectors the ground truth records for it.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/synth/StackGenerator.h"
#include "core/synth/StainProtocol.h"

namespace wsi {
namespace {

SynthParams stained(const std::string& protocol) {
  SynthParams p = synthPreset("tiny");
  p.seed = 3;
  p.sections = 2;
  p.stains = {protocol};
  p.stainHueDeg = 4;
  return p;
}

cv::Vec3f vec(const Json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

// Per pixel concentrations (CV_32FC3) of the three stains `names` by least squares on the OD.
cv::Mat unmix(const cv::Mat& rgb, const Json& vectors, const std::vector<std::string>& names) {
  cv::Matx33f m;
  for (int k = 0; k < 3; ++k) {
    const cv::Vec3f v = vec(vectors[names[k]]);
    for (int c = 0; c < 3; ++c) m(c, k) = v[c];
  }
  cv::Mat od;
  rgb.convertTo(od, CV_32FC3, 1 / 255.0);
  cv::max(od, 1 / 255.0, od);
  cv::log(od, od);
  od *= -1 / std::log(10.f);  // OD = -log10(I / 255)
  cv::Mat out;
  cv::transform(od, out, cv::Mat(m.inv()));
  return out;
}

struct Rendered {
  cv::Mat rgb;
  Json gt, stain;               // the ground truth and its sections[i].stain
  cv::Mat lumen, wall, tissue;  // CV_8U masks over the whole section
  std::vector<cv::Mat> lumens;  // per vessel, over the whole section
};

// Section 1 of the stack, with the union of its lumens, a 1..4 px ring outside them (inside every
// wall) and the tissue away from the vessels.
Rendered render(const SynthParams& p, int section = 1) {
  std::vector<std::vector<SynthVesselMask>> masks;
  const Json gt = synthGroundTruth(p, &masks);
  Rendered r;
  const cv::Rect all(0, 0, p.width, p.height);
  r.rgb = renderSynthRegion(p, section, all);
  r.gt = gt;
  r.stain = gt["sections"][section]["stain"];
  r.lumen = cv::Mat::zeros(all.size(), CV_8U);
  for (const SynthVesselMask& m : masks[section]) {
    r.lumens.push_back(cv::Mat::zeros(all.size(), CV_8U));
    m.mask.copyTo(r.lumens.back()(cv::Rect(m.offset, m.mask.size())));
    r.lumen |= r.lumens.back();
  }
  cv::Mat dist, grey;
  cv::distanceTransform(~r.lumen, dist, cv::DIST_L2, 3);
  r.wall = (dist > 1.5) & (dist < 4.5);
  cv::cvtColor(r.rgb, grey, cv::COLOR_RGB2GRAY);
  r.tissue = (grey < 225) & (dist > 60);
  return r;
}

double meanOf(const cv::Mat& conc, int channel, const cv::Mat& mask) { return cv::mean(conc, mask)[channel]; }

const std::vector<std::string> kHed = {"hematoxylin", "eosin", "dab"};

}  // namespace

TEST(StainProtocol, NamesAreKnownAndCombinedIsTheDefault) {
  for (const std::string& n : synth::stainProtocolNames()) EXPECT_NE(synth::findStainProtocol(n), nullptr) << n;
  EXPECT_EQ(synth::findStainProtocol("bogus"), nullptr);
  EXPECT_EQ(SynthParams{}.stains, std::vector<std::string>{"combined"});
}

TEST(StainProtocol, DabOnTheWallInCd31AndNotInHe) {
  const Rendered cd31 = render(stained("cd31")), he = render(stained("he")), nuclear = render(stained("nuclear"));
  ASSERT_GT(cv::countNonZero(cd31.wall), 500);
  const double dCd31 = meanOf(unmix(cd31.rgb, cd31.stain["od_vectors"], kHed), 2, cd31.wall);
  const double dHe = meanOf(unmix(he.rgb, he.stain["od_vectors"], kHed), 2, he.wall);
  const double dNuc = meanOf(unmix(nuclear.rgb, nuclear.stain["od_vectors"], kHed), 2, nuclear.wall);
  EXPECT_GT(dCd31, 0.25) << "CD31: the wall must be DAB-positive";
  EXPECT_LT(std::fabs(dHe), 0.06) << "H&E has no DAB";
  EXPECT_LT(std::fabs(dNuc), 0.06) << "a hematoxylin-only stain has no DAB";
}

TEST(StainProtocol, EosinOnlyInHe) {
  const Rendered he = render(stained("he"));
  const double eHe = meanOf(unmix(he.rgb, he.stain["od_vectors"], kHed), 1, he.tissue);
  EXPECT_GT(eHe, 0.08) << "H&E tissue must be eosinophilic";
  for (const char* ihc : {"cd31", "cd31-sma", "nuclear", "ki67"}) {
    const Rendered r = render(stained(ihc));
    const double e = meanOf(unmix(r.rgb, r.stain["od_vectors"], kHed), 1, r.tissue);
    EXPECT_LT(std::fabs(e), 0.25 * eHe) << ihc << ": IHC has no eosin";
  }
}

TEST(StainProtocol, FastRedRingOnlyInTheDoubleStain) {
  // Unmix hematoxylin, DAB and fast red just outside the wall ring of the vessels with an SMA ring.
  const std::vector<std::string> hdr = {"hematoxylin", "dab", "fast_red"};
  auto ringRed = [&](const std::string& protocol) {
    const Rendered r = render(stained(protocol));
    cv::Mat ring = cv::Mat::zeros(r.lumen.size(), CV_8U);
    for (size_t v = 0; v < r.lumens.size(); ++v) {
      if (!r.gt["vessels"][v]["sma"].get<bool>()) continue;
      // The ring runs from 1.18..1.3 to 1.53..1.9 lumen radii: dilate the lumen by 0.36..0.45 of it.
      const double rad = std::sqrt(cv::countNonZero(r.lumens[v]) / 3.14159);
      cv::Mat a, b;
      const auto disc = [](double radius) {
        return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(1, 1) * (2 * int(radius) + 1));
      };
      cv::dilate(r.lumens[v], a, disc(0.36 * rad));
      cv::dilate(r.lumens[v], b, disc(0.45 * rad));
      ring |= b & ~a;
    }
    EXPECT_GT(cv::countNonZero(ring), 300) << protocol;
    return meanOf(unmix(r.rgb, r.stain["od_vectors"], hdr), 2, ring & ~r.lumen);
  };
  const double both = ringRed("cd31-sma"), cd31 = ringRed("cd31");
  EXPECT_GT(both, 0.15);
  EXPECT_LT(cd31, 0.3 * both);
}

TEST(StainProtocol, NucleiCarryHematoxylinInEveryProtocol) {
  // Nuclei found in the H&E rendering (hematoxylin well above its tissue median) must stand out in
  // hematoxylin under every other protocol too (the same cells: same section, same geometry).
  const Rendered he = render(stained("he"));
  const cv::Mat heConc = unmix(he.rgb, he.stain["od_vectors"], kHed);
  std::vector<cv::Mat> ch;
  cv::split(heConc, ch);
  cv::Mat nuclei = (ch[0] > 0.55) & he.tissue;
  cv::erode(nuclei, nuclei, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  ASSERT_GT(cv::countNonZero(nuclei), 1000);  // enough nuclei to compare (1477 on this stack)
  for (const char* name : {"he", "cd31-sma", "cd31", "nuclear", "ki67", "combined"}) {
    const Rendered r = render(stained(name));
    const cv::Mat c = unmix(r.rgb, r.stain["od_vectors"], kHed);
    const double inNuclei = meanOf(c, 0, nuclei), elsewhere = meanOf(c, 0, r.tissue & ~nuclei);
    EXPECT_GT(inNuclei, 0.15) << name;
    EXPECT_GT(inNuclei, 2.0 * elsewhere) << name;
  }
}

TEST(StainProtocol, Ki67MarksAFractionOfTheNuclei) {
  SynthParams nuclear = stained("nuclear"), ki67 = stained("ki67");
  nuclear.width = nuclear.height = ki67.width = ki67.height = 2048;  // enough nuclei to count
  const Rendered he = render(nuclear), ki = render(ki67);
  std::vector<cv::Mat> hc, kc;
  cv::split(unmix(he.rgb, he.stain["od_vectors"], kHed), hc);
  cv::split(unmix(ki.rgb, ki.stain["od_vectors"], kHed), kc);
  cv::Mat grey;
  cv::cvtColor(he.rgb, grey, cv::COLOR_RGB2GRAY);
  const cv::Mat nuclei = (hc[0] > 0.25) & (grey < 225) & ~he.lumen;
  cv::Mat labels, stats, cents;
  const int n = cv::connectedComponentsWithStats(nuclei, labels, stats, cents, 8, CV_32S);
  std::vector<double> dab(n, 0.0);  // summed DAB per nucleus
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) dab[labels.at<int>(y, x)] += kc[2].at<float>(y, x);
  int counted = 0, positive = 0;
  for (int l = 1; l < n; ++l) {
    const int area = stats.at<int>(l, cv::CC_STAT_AREA);
    if (area < 20) continue;
    ++counted;
    positive += dab[l] / area > 0.15;
  }
  ASSERT_GT(counted, 150);
  const double fraction = double(positive) / counted;
  EXPECT_GT(fraction, 0.07);
  EXPECT_LT(fraction, 0.3);
}

TEST(StainProtocol, HueVariesPerSlideWithinTheLimit) {
  std::mt19937_64 rng(9);
  synth::StainVectors base = synth::baseStainVectors();
  for (auto& b : base.v) {  // Ruifrok's vectors are unit to 3 digits only
    const float n = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    for (float& x : b) x /= n;
  }
  double sum = 0;
  int n = 0;
  for (int t = 0; t < 50; ++t) {
    const synth::StainVectors v = synth::perturbStainVectors(base, 5.0, rng);
    for (int s = 0; s < 5; ++s) {
      double dot = 0, norm = 0;
      for (int c = 0; c < 3; ++c) dot += v.v[s][c] * base.v[s][c], norm += v.v[s][c] * v.v[s][c];
      EXPECT_NEAR(norm, 1.0, 1e-5);
      const double deg = std::acos(std::min(1.0, dot / std::sqrt(norm))) * 180 / 3.14159265358979;
      EXPECT_LE(deg, 5.01);
      sum += deg, ++n;
    }
  }
  EXPECT_GT(sum / n, 1.5) << "the vectors hardly move";
  const synth::StainVectors same = synth::perturbStainVectors(base, 0.0, rng);
  for (int s = 0; s < 5; ++s)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(same.v[s][c], base.v[s][c]);
  // In a stack, every section gets its own hue.
  SynthParams p = stained("cd31");
  const Json gt = synthGroundTruth(p);
  EXPECT_NE(gt["sections"][0]["stain"]["od_vectors"]["dab"], gt["sections"][1]["stain"]["od_vectors"]["dab"]);
}

}  // namespace wsi
