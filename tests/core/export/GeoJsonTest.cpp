// QuPath GeoJSON: reading QuPath's shapes, the "geojson" export of ROI boxes and lumen outlines
// mapped back onto each section's own (rotated) slide, and the round trip import → export →
// import giving the same polygons within 1 px.
#include "core/export/GeoJson.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/Error.h"
#include "tests/core/export/ExportFixture.h"

namespace wsi::testing {
namespace {

double segmentDistance(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d d = b - a;
  const double len2 = d.dot(d);
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return cv::norm(p - (a + t * d));
}

double distanceToRing(const cv::Point2d& p, const std::vector<cv::Point2d>& ring) {
  double best = 1e300;
  for (size_t i = 0; i < ring.size(); ++i)
    best = std::min(best, segmentDistance(p, ring[i], ring[(i + 1) % ring.size()]));
  return best;
}

// Symmetric Hausdorff distance of two closed outlines (edges sampled every 0.1 px).
double hausdorff(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b) {
  double worst = 0;
  for (const auto* pair : {&a, &b}) {
    const auto& from = *pair;
    const auto& to = pair == &a ? b : a;
    for (size_t i = 0; i < from.size(); ++i) {
      const cv::Point2d p = from[i], q = from[(i + 1) % from.size()];
      const int steps = std::max(1, int(cv::norm(q - p) / 0.1));
      for (int s = 0; s < steps; ++s) worst = std::max(worst, distanceToRing(p + (q - p) * (double(s) / steps), to));
    }
  }
  return worst;
}

// An irregular lumen outline on slice k's slide around the ROI centre (mapped from the reference).
std::vector<cv::Point2d> lumenOnSlide(const StackTransforms& t, int roi, size_t k) {
  const cv::Rect& b = t.rois[size_t(roi)].box0;
  const cv::Point2d centreRef(b.x + b.width / 2.0 + 3.0 * double(k), b.y + b.height / 2.0);
  const cv::Point2d c = apply(Transform(t.finalToRef[size_t(roi)][k].inverse()), centreRef);
  std::vector<cv::Point2d> ring;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * M_PI * i / 40;
    const double r = 45 + 12 * std::sin(3 * a) + 0.37 * double(k);
    ring.emplace_back(c.x + 1.3 * r * std::cos(a), c.y + r * std::sin(a));
  }
  return ring;
}

RegisteredMasks frameOf(const RoiSpec& roi, size_t sections) {
  RegisteredMasks m;
  m.roiName = roi.name;
  m.box0 = roi.box0;
  m.downsample = 1;  // the round trip's precision is the mask pixel
  m.sections.resize(sections);
  return m;
}

std::vector<GeoFeature> exportedFor(const std::string& dir, const std::string& slide) {
  const std::string stem = std::filesystem::path(slide).stem().string();
  return readGeoJson(dir + "/" + stem + ".geojson");
}

}  // namespace

using GeoJsonTest = ExportFixture;

TEST_F(GeoJsonTest, RoundTripImportExportImportWithinOnePixel) {
  ExportInput in = input();
  const StackTransforms& t = in.transforms;
  const size_t n = t.files.size();
  // Import: the polygons drawn on each slide become the ROI's registered masks.
  std::vector<std::vector<cv::Point2d>> drawn(n);
  RegisteredMasks masks = frameOf(t.rois[0], n);
  for (size_t k = 0; k < n; ++k) {
    drawn[k] = lumenOnSlide(t, 0, k);
    masks.sections[k] = polygonsToFrameMask(masks, {drawn[k]}, t.finalToRef[0][k]);
    ASSERT_GT(cv::countNonZero(masks.sections[k]), 8000) << "section " << k;
  }
  in.masks = {masks};
  ExportParams p;
  p.kind = ExportKind::GeoJson;
  const std::string out = outDir("geojson");
  const ExportResult r = runExport(in, p, out, Progress::none());
  ASSERT_EQ(r.files.size(), n);
  // Export: per slide, every ROI box and the lumen outline on that slide; back within 1 px.
  RegisteredMasks again = frameOf(t.rois[0], n);
  double worst = 0;
  for (size_t k = 0; k < n; ++k) {
    const std::vector<GeoFeature> features = exportedFor(out, t.files[k]);
    ASSERT_EQ(features.size(), t.rois.size() + 1);
    int lumens = 0;
    for (const GeoFeature& f : features) {
      if (f.classification != kLumenClass) continue;
      ++lumens;
      EXPECT_EQ(f.name, t.rois[0].name + " lumen");
      ASSERT_EQ(f.polygons.size(), 1u);
      worst = std::max(worst, hausdorff(f.polygons[0], drawn[k]));
      again.sections[k] = polygonsToFrameMask(again, f.polygons, t.finalToRef[0][k]);
    }
    EXPECT_EQ(lumens, 1);
  }
  std::printf("round trip: largest outline distance %.3f px over %zu sections\n", worst, n);
  EXPECT_LE(worst, 1.0);
  // Import again: the same masks (a pixel may flip on the outline).
  for (size_t k = 0; k < n; ++k) {
    cv::Mat diff;
    cv::bitwise_xor(masks.sections[k], again.sections[k], diff);
    EXPECT_LE(cv::countNonZero(diff), cv::countNonZero(masks.sections[k]) / 200) << "section " << k;
  }
}

// The ROI box is the drawn rectangle on the reference slide, and on a rotated section the same
// tissue: a rotated box whose centre maps to the ROI's centre.
TEST_F(GeoJsonTest, RoiBoxesMapBackOntoEachSlide) {
  const ExportInput in = input();
  const StackTransforms& t = in.transforms;
  ExportParams p;
  p.kind = ExportKind::GeoJson;
  const std::string out = outDir("geojson-rois");
  runExport(in, p, out, Progress::none());
  for (size_t k = 0; k < t.files.size(); ++k) {
    const std::vector<GeoFeature> f = exportedFor(out, t.files[k]);
    ASSERT_EQ(f.size(), t.rois.size());  // no masks: the boxes only
    for (size_t r = 0; r < t.rois.size(); ++r) {
      EXPECT_EQ(f[r].classification, kRoiClass);
      EXPECT_EQ(f[r].name, t.rois[r].name);
      const cv::Rect& b = t.rois[r].box0;
      const cv::Point2d centre = apply(t.finalToRef[r][k], polygonCentroid(f[r].polygons[0]));
      EXPECT_LT(cv::norm(centre - cv::Point2d(b.x + b.width / 2.0, b.y + b.height / 2.0)), 0.05);
      if (k == size_t(t.reference)) {
        EXPECT_EQ(asRectangle(f[r].polygons[0]), std::optional<cv::Rect>(b));
      }
    }
  }
  // At least one section is rotated enough that its box is no longer axis-aligned.
  bool rotated = false;
  for (size_t k = 0; k < t.files.size(); ++k)
    rotated = rotated || !asRectangle(exportedFor(out, t.files[k])[0].polygons[0]);
  EXPECT_TRUE(rotated);
}

TEST(GeoJson, ReadsQuPathShapes) {
  const Json j = Json::parse(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "id": "a1", "geometry": {"type": "Polygon", "coordinates":
       [[[100, 200], [400, 200], [400, 500], [100, 500], [100, 200]]]},
     "properties": {"objectType": "annotation", "name": "artery", "classification": {"name": "Region*", "color": [0, 0, 180]}}},
    {"type": "Feature", "geometry": {"type": "MultiPolygon", "coordinates":
       [[[[1, 1], [5, 1], [3, 4], [1, 1]]], [[[10, 10], [15, 10], [12, 14], [10, 10]], [[11, 11], [12, 11], [12, 12], [11, 11]]]]},
     "properties": {"classification": "Lumen"}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [3, 4]}, "properties": {}}]})");
  int skipped = 0;
  const std::vector<GeoFeature> f = geoJsonFromJson(j, "qupath.geojson", &skipped);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(skipped, 1);
  EXPECT_EQ(f[0].name, "artery");
  EXPECT_EQ(f[0].classification, "Region*");
  EXPECT_EQ(asRectangle(f[0].polygons.at(0)), std::optional<cv::Rect>(cv::Rect(100, 200, 300, 300)));
  EXPECT_EQ(f[1].classification, "Lumen");
  ASSERT_EQ(f[1].polygons.size(), 2u);  // the hole of the second polygon is dropped
  EXPECT_EQ(f[1].polygons[1].size(), 3u);
  EXPECT_FALSE(asRectangle(f[1].polygons[0]));
  // What we write reads back the same.
  const std::vector<GeoFeature> back = geoJsonFromJson(geoJsonToJson(f), "ours");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].polygons, f[1].polygons);
  EXPECT_EQ(geoJsonToJson(f)["features"][0]["geometry"]["coordinates"][0].size(), 5u);  // closed ring
  EXPECT_EQ(geoJsonToJson(f)["features"][1]["geometry"]["type"], "MultiPolygon");
}

TEST(GeoJson, MalformedFilesNameTheFeature) {
  const auto error = [](const std::string& text) {
    try {
      geoJsonFromJson(Json::parse(text), "bad.geojson");
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(R"({"type": "Topology"})").find("not GeoJSON"), std::string::npos);
  EXPECT_NE(error(R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry":
      {"type": "Polygon", "coordinates": [[[0, 0], [1, "x"], [2, 2]]]}}]})")
                .find("features[0].geometry.coordinates[0][1]"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 1]]]}}])")
                .find("at least 3 points"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "FeatureCollection", "features": [7]})").find("features[0]: must be a GeoJSON Feature"),
            std::string::npos);
}

}  // namespace wsi::testing
