#pragma once
// QuPath's GeoJSON annotations, in and out: a FeatureCollection of Features whose geometries are
// Polygons (or MultiPolygons) in level-0 px of one slide, with a `name` and a `classification`
// ({"name": …, "color": [r, g, b]}) in their properties — what QuPath's "Export objects as GeoJSON"
// writes and "Import objects from file" reads.
//
// Mapping between a slide and the registered frame: a point p of slice k's level-0 frame lies at
// toRef[k]·p in the reference frame (the registration's finalToRef of the ROI); mask pixel (c, r)
// of RegisteredMasks covers the reference level-0 square box.tl + [c, c+1)·downsample, so its
// centre is box.tl + (c + ½)·downsample. Outlines are traced through the mask pixels' centres:
// the precision of a round trip is the mask's pixel (downsample level-0 px).
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Transform.h"
#include "core/lumen/RegisteredMasks.h"

namespace wsi {

// Classifications written and recognised (QuPath creates missing classes on import).
inline constexpr const char* kRoiClass = "ROI";
inline constexpr const char* kLumenClass = "Lumen";

struct GeoFeature {
  std::string name;
  std::string classification;                      // empty when unclassified
  std::vector<std::vector<cv::Point2d>> polygons;  // outer rings in level-0 px, not closed (holes dropped)
  int colour = 0xff0000;                           // 0xRRGGBB, written with the classification
};

// FeatureCollection, a single Feature or an array of Features. IoError naming the file and the
// feature for malformed content; geometries other than (Multi)Polygon are skipped and counted.
std::vector<GeoFeature> readGeoJson(const std::string& path, int* skipped = nullptr);
std::vector<GeoFeature> geoJsonFromJson(const Json& j, const std::string& subject, int* skipped = nullptr);
Json geoJsonToJson(const std::vector<GeoFeature>& features);
void writeGeoJson(const std::string& path, const std::vector<GeoFeature>& features);  // atomic

// The axis-aligned rectangle a ring describes (4 corners, edges parallel to the axes within
// `tolerance` px), rounded to whole px; nullopt for any other shape.
std::optional<cv::Rect> asRectangle(const std::vector<cv::Point2d>& ring, double tolerance = 0.5);

// `box0` (reference level-0 px) as a polygon on slice k: the corners mapped by toRef⁻¹.
std::vector<cv::Point2d> boxOnSlide(const cv::Rect& box0, const Transform& toRef);
// The outlines of `mask` (section k of `masks`) as polygons on slice k's slide (level-0 px).
std::vector<std::vector<cv::Point2d>> maskOutlinesOnSlide(const RegisteredMasks& masks, const cv::Mat& mask,
                                                          const Transform& toRef);
// Polygons on slice k's slide, filled into a mask of `masks`' frame (maskSize(), 0/255).
cv::Mat polygonsToFrameMask(const RegisteredMasks& masks, const std::vector<std::vector<cv::Point2d>>& polygons,
                            const Transform& toRef);
// The centroid of a polygon (its vertices' mean for a degenerate one).
cv::Point2d polygonCentroid(const std::vector<cv::Point2d>& ring);

}  // namespace wsi
