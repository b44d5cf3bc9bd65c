#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/SlideFactory.h"
#include "core/synth/StackGenerator.h"
#include "core/synth/TissueBlock.h"

namespace wsi {
namespace {

SynthParams tiny(uint64_t seed = 1) {
  SynthParams p = synthPreset("tiny");
  p.seed = seed;
  return p;
}

cv::Mat luminance(const cv::Mat& rgb) {
  cv::Mat g;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  return g;
}

cv::Rect maskRect(const SynthVesselMask& m) { return {m.offset, m.mask.size()}; }

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

}  // namespace

TEST(StackGenerator, DeterministicForASeed) {
  const cv::Rect r(300, 300, 300, 300);
  const cv::Mat a = renderSynthRegion(tiny(5), 1, r), b = renderSynthRegion(tiny(5), 1, r);
  EXPECT_TRUE(sameBytes(a, b));
  EXPECT_FALSE(sameBytes(a, renderSynthRegion(tiny(6), 1, r)));
  EXPECT_FALSE(sameBytes(a, renderSynthRegion(tiny(5), 2, r)));
  std::vector<std::vector<SynthVesselMask>> m1, m2;
  const Json g1 = synthGroundTruth(tiny(5), &m1), g2 = synthGroundTruth(tiny(5), &m2);
  EXPECT_EQ(g1.dump(), g2.dump());
  ASSERT_EQ(m1.size(), m2.size());
  for (size_t i = 0; i < m1.size(); ++i)
    for (size_t k = 0; k < m1[i].size(); ++k) EXPECT_TRUE(sameBytes(m1[i][k].mask, m2[i][k].mask));
}

TEST(StackGenerator, LumenMasksAreWhiteInTheImageAndRingedByDarkWall) {
  const SynthParams p = tiny(3);
  std::vector<std::vector<SynthVesselMask>> masks;
  const Json gt = synthGroundTruth(p, &masks);
  int checkedRings = 0;
  for (int i = 0; i < p.sections; ++i) {
    for (size_t k = 0; k < masks[i].size(); ++k) {
      const SynthVesselMask& m = masks[i][k];
      ASSERT_GT(cv::countNonZero(m.mask), 500) << "section " << i << " " << m.id;
      EXPECT_EQ(gt["sections"][i]["vessels"][k]["lumen_area_px"].get<int>(), cv::countNonZero(m.mask));
      const cv::Rect box(m.offset.x - 16, m.offset.y - 16, m.mask.cols + 32, m.mask.rows + 32);
      const cv::Mat rgb = renderSynthRegion(p, i, box);
      cv::Mat mask = cv::Mat::zeros(box.size(), CV_8U), others = mask.clone();
      m.mask.copyTo(mask(cv::Rect(16, 16, m.mask.cols, m.mask.rows)));
      for (size_t o = 0; o < masks[i].size(); ++o) {  // other lumens (a branch) are white too
        const cv::Rect r = (maskRect(masks[i][o]) - box.tl()) & cv::Rect(cv::Point(), box.size());
        if (o != k && r.area() > 0) others(r) |= masks[i][o].mask(r + box.tl() - masks[i][o].offset);
      }
      EXPECT_GT(cv::mean(luminance(rgb), mask)[0], 220.0) << "section " << i << " " << m.id;
      cv::Mat outer, inner;
      cv::dilate(mask, outer, cv::getStructuringElement(cv::MORPH_ELLIPSE, {11, 11}));
      cv::dilate(mask, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
      cv::Mat ring = outer & ~inner & ~others;
      if (cv::countNonZero(ring) < 100) continue;
      const cv::Scalar c = cv::mean(rgb, ring);
      EXPECT_LT((c[0] + c[1] + c[2]) / 3, 190.0) << "wall ring not dark, section " << i << " " << m.id;
      EXPECT_GT(c[0], c[2] + 20) << "wall ring not brown/red, section " << i << " " << m.id;
      ++checkedRings;
    }
  }
  EXPECT_GE(checkedRings, p.sections * 2);
}

TEST(StackGenerator, ArtefactsAreWhereTheGroundTruthSays) {
  int missing = 0, tears = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const SynthParams p = tiny(seed);
    const Json gt = synthGroundTruth(p);
    for (const Json& s : gt["sections"])
      for (const Json& a : s["artefacts"]) {
        const std::string type = a["type"];
        if (type != "missing" && type != "tear") continue;
        const cv::Rect box = rectFromJson(a["bbox"], "bbox") & cv::Rect(0, 0, p.width, p.height);
        const cv::Mat rgb = renderSynthRegion(p, s["index"].get<int>(), box);
        cv::Mat white;
        cv::inRange(rgb, cv::Scalar(228, 228, 228), cv::Scalar(255, 255, 255), white);
        const double frac = cv::countNonZero(white) / double(box.area());
        if (type == "missing") {
          EXPECT_GT(frac, 0.4) << "seed " << seed << " section " << s["index"];
          ++missing;
        } else {
          cv::Mat labels, stats, cents;
          const int n = cv::connectedComponentsWithStats(white, labels, stats, cents);
          int biggest = 0;
          for (int l = 1; l < n; ++l) biggest = std::max(biggest, stats.at<int>(l, cv::CC_STAT_AREA));
          EXPECT_GT(biggest, 150) << "no white gap in tear, seed " << seed << " section " << s["index"];
          ++tears;
        }
      }
  }
  EXPECT_GE(missing, 1);
  EXPECT_GE(tears, 1);
}

TEST(StackGenerator, TrueTransformsMapTheRoiCentreOntoTheLumen) {
  const SynthParams p = tiny(2);
  std::vector<std::vector<SynthVesselMask>> masks;
  const Json gt = synthGroundTruth(p, &masks);
  const Transform b0 = transformFromJson(gt["sections"][0]["block_to_section"], "b0");
  for (size_t v = 0; v < gt["vessels"].size(); ++v) {
    const cv::Rect roi = rectFromJson(gt["vessels"][v]["roi"], "roi");
    // The suggested box: 5.5 lumen diameters of the reference section, at least 96 px.
    const double area = gt["sections"][0]["vessels"][v]["lumen_area_px"].get<double>();
    if (area > 0) {
      EXPECT_NEAR(roi.width, std::max(96.0, 11.0 * std::sqrt(area / CV_PI)), 1.0) << "vessel " << v;
    }
    EXPECT_GE(roi.width, 96);
    const cv::Point2d c0(roi.x + roi.width / 2.0, roi.y + roi.height / 2.0);
    const Json& line = gt["vessels"][v]["centerline_block"];
    for (int i = 0; i < p.sections; ++i) {
      const Transform bi = transformFromJson(gt["sections"][i]["block_to_section"], "bi");
      const Transform toRef = b0 * bi.inverse();  // section i -> reference, rigid part
      const cv::Point2d predicted = apply(toRef.inverse(), c0);
      const cv::Moments mo = cv::moments(masks[i][v].mask, true);
      const cv::Point2d centroid = cv::Point2d(masks[i][v].offset) + cv::Point2d(mo.m10 / mo.m00, mo.m01 / mo.m00);
      // The vessel itself drifts through z; allow that drift plus the small warp.
      double drift = 0;
      for (const Json& q : line)
        if (std::abs(q[2].get<double>() - gt["sections"][i]["z_um"].get<double>()) < 1e-6)
          for (const Json& q0 : line)
            if (std::abs(q0[2].get<double>()) < 1e-6)
              drift = std::hypot(q[0].get<double>() - q0[0].get<double>(), q[1].get<double>() - q0[1].get<double>());
      EXPECT_LT(cv::norm(predicted - centroid), drift + 6.0) << "vessel " << v << " section " << i;
      const cv::Point2d rc(gt["sections"][i]["vessels"][v]["roi_center"][0],
                           gt["sections"][i]["vessels"][v]["roi_center"][1]);
      // (The same allowance as above: an artefact beside a vessel can move its tissue a few px more.)
      EXPECT_LT(cv::norm(rc - centroid), drift + 6.0) << "roi_center, vessel " << v << " section " << i;
    }
  }
}

// The tissue landmarks: on a ring of 0.3 × the box side about the ROI centre in the reference section,
// at most 8 per vessel and at least half of them over the stack (those in tissue, off the lumens; a
// branch beside its parent keeps fewer), and in every other section where the true
// rigid transform puts them give or take the section's warp (median within 6 px; a landmark in a gap
// or fold is null there).
TEST(StackGenerator, TissueLandmarksRingTheRoiAndFollowTheSections) {
  const SynthParams p = tiny(2);
  const Json gt = synthGroundTruth(p, nullptr);
  const Transform b0 = transformFromJson(gt["sections"][0]["block_to_section"], "b0");
  size_t kept = 0;
  for (size_t v = 0; v < gt["vessels"].size(); ++v) {
    const cv::Rect roi = rectFromJson(gt["vessels"][v]["roi"], "roi");
    const cv::Point2d c0(roi.x + roi.width / 2.0, roi.y + roi.height / 2.0);
    const Json& l0 = gt["sections"][0]["vessels"][v]["roi_landmarks"];
    kept += l0.size();
    EXPECT_LE(l0.size(), 8u);
    std::vector<double> off;
    int known = 0, total = 0;
    for (size_t k = 0; k < l0.size(); ++k) {
      ASSERT_FALSE(l0[k].is_null());
      const cv::Point2d q0(l0[k][0].get<double>(), l0[k][1].get<double>());
      EXPECT_NEAR(cv::norm(q0 - c0), 0.3 * roi.width, 0.5) << "vessel " << v << " landmark " << k;
      for (int i = 1; i < p.sections; ++i) {
        const Json& q = gt["sections"][i]["vessels"][v]["roi_landmarks"].at(k);
        ++total;
        if (q.is_null()) continue;
        ++known;
        const Transform toRef = b0 * transformFromJson(gt["sections"][i]["block_to_section"], "bi").inverse();
        off.push_back(cv::norm(apply(toRef.inverse(), q0) - cv::Point2d(q[0].get<double>(), q[1].get<double>())));
      }
    }
    EXPECT_GE(known, 0.8 * total) << "vessel " << v;
    ASSERT_FALSE(off.empty());
    std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
    EXPECT_LT(off[off.size() / 2], 6.0) << "vessel " << v;
  }
  EXPECT_GE(kept, 4 * gt["vessels"].size());
}

// Vessels never share a lumen in the reference section: bench seeds 2 and 3 had two vessels 0.5 and
// 0.9 x the sum of their radii apart (one merged lumen), and every tiny seed had lumens touching,
// because a vessel that found no place 4 x its radii from the others took the last random draw.
// Now it takes the farthest one.
TEST(StackGenerator, MainVesselsAreApart) {
  for (const char* preset : {"bench", "tiny"})
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      SynthParams p = synthPreset(preset);
      p.seed = seed;
      const synth::TissueBlock block(p);
      double closest = 1e9;
      for (const auto& a : block.tubes())
        for (const auto& b : block.tubes())
          if (&a < &b && a.parent < 0 && b.parent < 0)
            closest = std::min(closest, (a.p0 - b.p0).norm() / (a.r0 + b.r0));
      EXPECT_GT(closest, 1.5) << preset << " seed " << seed;
    }
}

// A branch that leaves its parent inside the stack (branchStart >= 0) is absent from the first
// section; its ROI is its parent's box, which holds the junction, and it appears further down.
TEST(StackGenerator, ABranchInsideTheStackTakesItsParentsBox) {
  SynthParams p = synthPreset("tiny");
  p.sections = 8;
  p.branchStart = 0.4;
  const std::string dir = std::string(WSI_TEST_TMP_DIR) + "/synth-branch-inside";
  std::filesystem::remove_all(dir);
  generateStack(p, dir, Progress::none());
  const Json gt = readJsonFile(dir + "/ground_truth.json");
  std::string branch, parent;
  Json branchRoi, parentRoi;
  for (const auto& v : gt["vessels"])
    if (!v["branch_of"].is_null()) branch = v["id"], parent = v["branch_of"], branchRoi = v["roi"];
  for (const auto& v : gt["vessels"])
    if (v["id"] == parent) parentRoi = v["roi"];
  ASSERT_FALSE(branch.empty());
  EXPECT_EQ(branchRoi, parentRoi);
  EXPECT_GT(branchRoi[2].get<int>(), 0);
  const auto has = [&](const Json& section) {
    for (const auto& v : section["vessels"])
      if (v["id"] == branch && v["lumen_area_px"].get<int>() > 0) return true;
    return false;
  };
  EXPECT_FALSE(has(gt["sections"][0]));
  EXPECT_TRUE(has(gt["sections"][7]));
  SynthParams bad = p;
  bad.branchStart = 2;
  EXPECT_EQ(bad.validate().size(), 1u);
}

TEST(StackGenerator, WritesSlidesOpenSlideReadsBack) {
  SynthParams p = tiny(4);
  p.sections = 2;
  const std::string dir = std::string(WSI_TEST_TMP_DIR) + "/synth-stack";
  std::filesystem::remove_all(dir);
  const SynthGroundTruthSummary s = generateStack(p, dir, Progress::none());
  ASSERT_EQ(s.files.size(), 2u);
  const Json gt = readJsonFile(dir + "/ground_truth.json");
  EXPECT_EQ(gt["generator"], "wsistack-synth");
  EXPECT_EQ(readJsonFile(dir + "/synth_params.json")["seed"].get<uint64_t>(), 4u);
  const SlidePtr slide = openSlide(s.files[1]);
  EXPECT_EQ(slide->levelSize(0), cv::Size(p.width, p.height));
  EXPECT_GE(slide->levelCount(), 3);
  ASSERT_TRUE(slide->mppX().has_value());
  EXPECT_NEAR(*slide->mppX(), p.mpp, 1e-3);
  const cv::Rect r(256, 384, 384, 256);
  cv::Mat diff;
  cv::absdiff(slide->readRegion(0, r), renderSynthRegion(p, 1, r), diff);
  EXPECT_LT(cv::mean(diff)[0], 6.0);
  for (const Json& v : gt["sections"][1]["vessels"]) {
    const cv::Mat m = cv::imread(dir + "/" + v["mask"].get<std::string>(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(m.empty());
    EXPECT_EQ(cv::countNonZero(m), v["lumen_area_px"].get<int>());
  }
}

}  // namespace wsi
