#include "core/export/GeoJson.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {
namespace {

constexpr int kFillShift = 8;  // fillPoly with 1/256 px vertex precision

class FeatureReader {
 public:
  FeatureReader(std::string subject, int* skipped) : m_subject(std::move(subject)), m_skipped(skipped) {}

  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw IoError(m_subject, field + ": " + reason);
  }

  std::vector<cv::Point2d> ring(const Json& j, const std::string& f) const {
    if (!j.is_array() || j.size() < 3) fail(f, "a polygon ring needs at least 3 points");
    std::vector<cv::Point2d> out;
    for (size_t i = 0; i < j.size(); ++i) {
      const Json& p = j[i];
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number() ||
          !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
        fail(f + "[" + std::to_string(i) + "]", "must be [x, y], got " + p.dump());
      out.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    if (out.size() > 1 && out.front() == out.back()) out.pop_back();  // GeoJSON rings repeat the first point
    return out;
  }

  void polygon(const Json& coords, const std::string& f, GeoFeature& out) const {
    if (!coords.is_array() || coords.empty()) fail(f, "a Polygon needs its rings");
    out.polygons.push_back(ring(coords[0], f + "[0]"));  // the outer ring; holes are not lumens
  }

  std::optional<GeoFeature> feature(const Json& j, const std::string& f) const {
    if (!j.is_object() || j.value("type", "") != "Feature") fail(f, "must be a GeoJSON Feature");
    GeoFeature out;
    if (j.contains("properties") && j["properties"].is_object()) {
      const Json& p = j["properties"];
      if (p.contains("name") && p["name"].is_string()) out.name = p["name"].get<std::string>();
      if (p.contains("classification")) {
        const Json& c = p["classification"];
        if (c.is_string()) out.classification = c.get<std::string>();
        else if (c.is_object() && c.contains("name") && c["name"].is_string())
          out.classification = c["name"].get<std::string>();
      }
    }
    const Json& g = j.contains("geometry") ? j["geometry"] : Json();
    const std::string type = g.is_object() ? g.value("type", "") : "";
    const std::string gf = f + ".geometry.coordinates";
    if (type == "Polygon") {
      polygon(g.value("coordinates", Json()), gf, out);
    } else if (type == "MultiPolygon" && g.value("coordinates", Json()).is_array()) {
      const Json& all = g["coordinates"];
      for (size_t i = 0; i < all.size(); ++i) polygon(all[i], gf + "[" + std::to_string(i) + "]", out);
    } else {
      if (m_skipped) ++*m_skipped;  // points, lines, …: nothing to import
      return std::nullopt;
    }
    return out;
  }

 private:
  std::string m_subject;
  int* m_skipped;
};

Json pointToJson(const cv::Point2d& p) {
  return Json::array({std::round(p.x * 100) / 100, std::round(p.y * 100) / 100});  // 0.01 px
}

// Reference level-0 ↔ mask px (pixel centres at integers).
cv::Point2d refToMask(const RegisteredMasks& m, const cv::Point2d& p) {
  return {(p.x - m.box0.x) / m.downsample - 0.5, (p.y - m.box0.y) / m.downsample - 0.5};
}
cv::Point2d maskToRef(const RegisteredMasks& m, const cv::Point2d& p) {
  return {m.box0.x + (p.x + 0.5) * m.downsample, m.box0.y + (p.y + 0.5) * m.downsample};
}

}  // namespace

std::vector<GeoFeature> geoJsonFromJson(const Json& j, const std::string& subject, int* skipped) {
  const FeatureReader rd(subject, skipped);
  std::vector<GeoFeature> out;
  const auto add = [&](const Json& f, const std::string& field) {
    if (auto feature = rd.feature(f, field)) out.push_back(std::move(*feature));
  };
  if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) add(j[i], "[" + std::to_string(i) + "]");
  } else if (j.is_object() && j.value("type", "") == "FeatureCollection") {
    const Json& features = j.contains("features") ? j["features"] : Json();
    if (!features.is_array()) rd.fail("features", "must be a list");
    for (size_t i = 0; i < features.size(); ++i) add(features[i], "features[" + std::to_string(i) + "]");
  } else if (j.is_object() && j.value("type", "") == "Feature") {
    add(j, "(feature)");
  } else {
    rd.fail("(top level)", "not GeoJSON: expected a FeatureCollection, a Feature or a list of Features");
  }
  return out;
}

std::vector<GeoFeature> readGeoJson(const std::string& path, int* skipped) {
  Json j;
  try {
    j = readJsonFile(path);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path, std::string("not valid JSON: ") + e.what());
  }
  return geoJsonFromJson(j, path, skipped);
}

Json geoJsonToJson(const std::vector<GeoFeature>& features) {
  Json all = Json::array();
  for (const GeoFeature& f : features) {
    Json polygons = Json::array();
    for (const auto& ring : f.polygons) {
      Json closed = Json::array();
      for (const cv::Point2d& p : ring) closed.push_back(pointToJson(p));
      if (!ring.empty()) closed.push_back(pointToJson(ring.front()));
      polygons.push_back(Json::array({closed}));
    }
    Json geometry = polygons.size() == 1 ? Json{{"type", "Polygon"}, {"coordinates", polygons[0]}}
                                         : Json{{"type", "MultiPolygon"}, {"coordinates", polygons}};
    Json props = {{"objectType", "annotation"}, {"name", f.name}};
    if (!f.classification.empty())
      props["classification"] = {{"name", f.classification},
                                 {"color", {(f.colour >> 16) & 255, (f.colour >> 8) & 255, f.colour & 255}}};
    all.push_back({{"type", "Feature"}, {"geometry", geometry}, {"properties", props}});
  }
  return {{"type", "FeatureCollection"}, {"features", all}};
}

void writeGeoJson(const std::string& path, const std::vector<GeoFeature>& features) {
  writeJsonFile(path, geoJsonToJson(features));
}

std::optional<cv::Rect> asRectangle(const std::vector<cv::Point2d>& ring, double tol) {
  if (ring.size() != 4) return std::nullopt;
  for (size_t i = 0; i < 4; ++i) {
    const cv::Point2d& a = ring[i];
    const cv::Point2d& b = ring[(i + 1) % 4];
    if (std::abs(a.x - b.x) > tol && std::abs(a.y - b.y) > tol) return std::nullopt;  // a slanted edge
  }
  double x0 = ring[0].x, x1 = x0, y0 = ring[0].y, y1 = y0;
  for (const auto& p : ring) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const int l = int(std::lround(x0)), t = int(std::lround(y0));
  const cv::Rect r(l, t, int(std::lround(x1)) - l, int(std::lround(y1)) - t);
  if (r.width <= 0 || r.height <= 0) return std::nullopt;
  return r;
}

std::vector<cv::Point2d> boxOnSlide(const cv::Rect& b, const Transform& toRef) {
  const Transform back = toRef.inverse();
  std::vector<cv::Point2d> out;
  for (const cv::Point2d& c : {cv::Point2d(b.x, b.y), cv::Point2d(b.x + b.width, b.y),
                               cv::Point2d(b.x + b.width, b.y + b.height), cv::Point2d(b.x, b.y + b.height)})
    out.push_back(apply(back, c));
  return out;
}

std::vector<std::vector<cv::Point2d>> maskOutlinesOnSlide(const RegisteredMasks& masks, const cv::Mat& mask,
                                                          const Transform& toRef) {
  std::vector<std::vector<cv::Point2d>> out;
  if (mask.empty()) return out;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const Transform back = toRef.inverse();
  for (const auto& c : contours) {
    if (c.size() < 3) continue;  // a one- or two-pixel speck has no outline to speak of
    std::vector<cv::Point2d> ring;
    for (const cv::Point& p : c) ring.push_back(apply(back, maskToRef(masks, cv::Point2d(p.x, p.y))));
    out.push_back(std::move(ring));
  }
  return out;
}

cv::Mat polygonsToFrameMask(const RegisteredMasks& masks, const std::vector<std::vector<cv::Point2d>>& polygons,
                            const Transform& toRef) {
  cv::Mat out(masks.maskSize(), CV_8UC1, cv::Scalar(0));
  std::vector<std::vector<cv::Point>> fixed;
  for (const auto& ring : polygons) {
    std::vector<cv::Point> pts;
    for (const cv::Point2d& p : ring) {
      const cv::Point2d m = refToMask(masks, apply(toRef, p));
      pts.emplace_back(int(std::lround(m.x * (1 << kFillShift))), int(std::lround(m.y * (1 << kFillShift))));
    }
    if (pts.size() >= 3) fixed.push_back(std::move(pts));
  }
  if (!fixed.empty()) cv::fillPoly(out, fixed, cv::Scalar(255), cv::LINE_8, kFillShift);
  return out;
}

cv::Point2d polygonCentroid(const std::vector<cv::Point2d>& ring) {
  double a = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const cv::Point2d& p = ring[i];
    const cv::Point2d& q = ring[(i + 1) % ring.size()];
    const double cross = p.x * q.y - q.x * p.y;
    a += cross, cx += (p.x + q.x) * cross, cy += (p.y + q.y) * cross;
  }
  if (std::abs(a) < 1e-9) {
    cv::Point2d mean(0, 0);
    for (const auto& p : ring) mean += p;
    return ring.empty() ? mean : mean / double(ring.size());
  }
  return {cx / (3 * a), cy / (3 * a)};
}

}  // namespace wsi
