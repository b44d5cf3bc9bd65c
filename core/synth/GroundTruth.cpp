// Ground truth of a synthetic stack (output contract, format_version 1): per section the rigid
// block->section transform, stain, artefacts with boxes, and per vessel a lumen mask rendered
// through the same mapping as the image, its area, where the reference ROI centre lands and where the
// tissue landmarks around it land.
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/synth/GroundTruth.h"
#include "core/synth/SectionRenderer.h"
#include "core/synth/StackGenerator.h"

namespace wsi {
namespace synth {

std::string sectionName(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "section-%02d", i + 1);
  return buf;
}

namespace {

// The lumen mask of one vessel slice, cropped to its bounding box plus a margin.
SynthVesselMask lumenMask(const SectionModel& m, const synth::VesselSlice& v) {
  const SynthParams& p = m.block().params();
  const double reach = v.r / v.cosTilt * 1.3 + 16 + m.maxDisplacement();
  const cv::Point2d c = m.toSection(v.cx, v.cy);
  const cv::Rect image(0, 0, p.width, p.height);
  const cv::Rect box =
      cv::Rect(cv::Point(int(c.x - reach), int(c.y - reach)), cv::Point(int(c.x + reach) + 2, int(c.y + reach) + 2)) &
      image;
  SynthVesselMask out;
  out.id = m.block().tubes()[v.tube].id;
  if (box.empty()) {  // the vessel has left the section: an empty 1-px mask at the nearest edge
    out.mask = cv::Mat::zeros(1, 1, CV_8U);
    out.offset = {std::clamp(int(c.x), 0, p.width - 1), std::clamp(int(c.y), 0, p.height - 1)};
    return out;
  }
  cv::Mat content;
  const cv::Mat full = synth::renderLumenMask(m, v.tube, box, p.lumenContent > 0 ? &content : nullptr);
  out.contentPx = content.empty() ? 0 : cv::countNonZero(content);
  const cv::Rect nz = cv::boundingRect(full);
  const int margin = 16;
  const cv::Rect crop = nz.area() > 0
                            ? (cv::Rect(nz.x - margin, nz.y - margin, nz.width + 2 * margin, nz.height + 2 * margin) &
                               cv::Rect(0, 0, box.width, box.height))
                            : cv::Rect(0, 0, std::min(box.width, 1), std::min(box.height, 1));
  out.mask = full(crop).clone();
  out.offset = box.tl() + crop.tl();
  return out;
}

cv::Point2d centroid(const SynthVesselMask& m) {
  const cv::Moments mo = cv::moments(m.mask, true);
  if (mo.m00 <= 0) return {-1, -1};
  return {m.offset.x + mo.m10 / mo.m00, m.offset.y + mo.m01 / mo.m00};
}

Json artefactsJson(const SectionModel& m) {
  Json arr = Json::array();
  for (const auto& a : m.artefacts())
    arr.push_back({{"type", synth::artefactName(a.type)},
                   {"bbox", rectToJson(a.bbox)},
                   {"near_vessel", a.nearVessel.empty() ? Json(nullptr) : Json(a.nearVessel)}});
  for (const auto& d : m.debris())
    arr.push_back({{"type", "debris"}, {"bbox", rectToJson(d.bbox)}, {"near_vessel", nullptr}});
  return arr;
}

// The protocol, the concentration scales and this slide's unit OD vectors (R, G, B) of each stain.
Json stainJson(const SectionModel& m) {
  const auto& s = m.stain();
  const auto vec = [&s](int k) { return Json::array({s.vectors.v[k][0], s.vectors.v[k][1], s.vectors.v[k][2]}); };
  return {
      {"protocol", m.protocol().name},
      {"hematoxylin", s.hematoxylin},
      {"eosin", s.eosin},
      {"dab", s.dab},
      {"fast_red", s.red},
      {"background_od", s.background},
      {"od_vectors",
       {{"hematoxylin", vec(0)}, {"eosin", vec(1)}, {"dab", vec(2)}, {"fast_red", vec(3)}, {"haemoglobin", vec(4)}}}};
}

Json centerline(const TissueBlock& block, const synth::VesselTube& t) {
  const SynthParams& p = block.params();
  const double step = p.sectionThicknessUm * 0.5, zEnd = block.sectionZ(p.sections - 1) + 2 * p.sectionThicknessUm;
  Json pts = Json::array();
  const double zStart = t.parent >= 0 ? t.z0 : -2 * p.sectionThicknessUm;
  if (t.parent >= 0) pts.push_back({t.centre(t.z0).x(), t.centre(t.z0).y(), t.z0});
  for (int k = int(std::ceil(zStart / step - 1e-9)); k * step <= zEnd + 1e-9; ++k) {  // hits every section's z
    const double z = k * step;
    if (t.parent >= 0 && z <= t.z0 + 1e-9) continue;
    const Eigen::Vector2d c = t.centre(z);
    pts.push_back({c.x(), c.y(), z});
  }
  return pts;
}

// Tissue landmarks of a vessel's ROI (section 0, block px): 8 points on a ring of 0.3 × the box side
// about its centre, kept when they lie in tissue, clear of every vessel's lumen and wall. The ROI
// centre lies in the lumen — glass, which no image shows moving — so the evaluation also measures the
// registration at these points of the tissue around it.
std::vector<cv::Point2d> tissueLandmarks(const SectionModel& m, const cv::Rect& box) {
  const cv::Point2d c(box.x + box.width / 2.0, box.y + box.height / 2.0);
  std::vector<cv::Point2d> out;
  for (int k = 0; k < 8; ++k) {
    const double a = k * CV_PI / 4;
    const cv::Point2d s = c + 0.3 * box.width * cv::Point2d(std::cos(a), std::sin(a));
    float bx, by;
    MapState st;
    m.toBlock(float(s.x), float(s.y), bx, by, st);
    bool clear = !st.white && !st.doubled && m.insideTissue(bx, by, 0);
    for (const auto& v : m.vessels()) clear = clear && std::hypot(bx - v.cx, by - v.cy) > v.outer();
    if (clear) out.push_back({bx, by});
  }
  return out;
}

// Where block point `b` lies in section `m`; null where it falls into a gap or a fold there.
Json landmarkInSection(const SectionModel& m, const cv::Point2d& b) {
  const cv::Point2d s = m.toSection(b.x, b.y);
  float bx, by;
  MapState st;
  m.toBlock(float(s.x), float(s.y), bx, by, st);
  if (st.white || st.doubled || std::hypot(bx - b.x, by - b.y) > 0.5) return nullptr;
  return {s.x, s.y};
}

}  // namespace

GroundTruthBuilder::GroundTruthBuilder(const TissueBlock& block)
    : m_block(block), m_rois(block.tubes().size()), m_roiBlock(block.tubes().size()),
      m_landmarksBlock(block.tubes().size()) {}

void GroundTruthBuilder::addSection(const SectionModel& m, std::vector<SynthVesselMask>& masks) {
  const int i = m.index();
  Json vessels = Json::array();
  masks.clear();
  for (const auto& v : m.vessels()) {
    SynthVesselMask mask = lumenMask(m, v);
    const int area = cv::countNonZero(mask.mask);
    if (i == 0) {  // the ROI box: centred on the lumen of the reference section
      const cv::Point2d c = area > 0 ? centroid(mask) : m.toSection(v.cx, v.cy);
      // 5.5 lumen diameters, at least 96 px: small vessels get the small boxes a user draws.
      // (A lumen hidden in the reference section: the tube's own radius.)
      const double radius = area > 0 ? std::sqrt(area / 3.14159265358979) : double(v.r);
      const int side = std::max(96, int(std::lround(5.5 * 2.0 * radius)));
      m_rois[v.tube] = cv::Rect(int(std::lround(c.x - side / 2.0)), int(std::lround(c.y - side / 2.0)), side, side);
      const cv::Rect& r = m_rois[v.tube];
      float bx, by;
      MapState st;
      m.toBlock(float(r.x + r.width / 2.0), float(r.y + r.height / 2.0), bx, by, st);
      m_roiBlock[v.tube] = {bx, by};
      m_landmarksBlock[v.tube] = tissueLandmarks(m, r);
    }
    const cv::Point2d rc = m.toSection(m_roiBlock[v.tube].x, m_roiBlock[v.tube].y);
    Json landmarks = Json::array();
    for (const cv::Point2d& b : m_landmarksBlock[v.tube]) landmarks.push_back(landmarkInSection(m, b));
    const std::string file = "masks/" + sectionName(i) + "_" + mask.id + ".png";
    vessels.push_back({{"id", mask.id},
                       {"mask", file},
                       {"mask_offset", {mask.offset.x, mask.offset.y}},
                       {"lumen_area_px", area},
                       {"roi_center", {rc.x, rc.y}},
                       {"roi_landmarks", landmarks},
                       {"content_px", mask.contentPx},
                       {"content_fraction", area > 0 ? double(mask.contentPx) / area : 0.0}});
    masks.push_back(std::move(mask));
  }
  if (i == 0)  // a branch that leaves its parent inside the stack: the parent's box holds the junction
    for (size_t t = 0; t < m_rois.size(); ++t)
      if (m_rois[t].empty() && m_block.tubes()[t].parent >= 0) {
        const auto p = size_t(m_block.tubes()[t].parent);
        m_rois[t] = m_rois[p], m_roiBlock[t] = m_roiBlock[p], m_landmarksBlock[t] = m_landmarksBlock[p];
      }
  m_sections.push_back({{"index", i},
                        {"file", sectionName(i) + ".tif"},
                        {"z_um", m.z()},
                        {"block_to_section", transformToJson(m.blockToSection())},
                        {"stain", stainJson(m)},
                        {"artefacts", artefactsJson(m)},
                        {"vessels", vessels}});
}

Json GroundTruthBuilder::finish() const {
  const SynthParams& params = m_block.params();
  Json gt = {
      {"generator", "wsistack-synth"}, {"format_version", 1},     {"seed", params.seed},
      {"preset", params.preset},       {"mpp", params.mpp},       {"section_thickness_um", params.sectionThicknessUm},
      {"width", params.width},         {"height", params.height}, {"stains", params.stains}};
  Json vessels = Json::array();
  for (size_t t = 0; t < m_block.tubes().size(); ++t) {
    const auto& tube = m_block.tubes()[t];
    vessels.push_back({{"id", tube.id},
                       {"roi", rectToJson(m_rois[t])},
                       {"centerline_block", centerline(m_block, tube)},
                       {"branch_of", tube.parent >= 0 ? Json(m_block.tubes()[tube.parent].id) : Json(nullptr)},
                       {"lumen_radius_px", tube.r0},
                       {"sma", tube.smaFrac > 0},
                       {"content", tube.contentFill > 0}});
  }
  gt["vessels"] = vessels;
  gt["sections"] = m_sections;
  return gt;
}

}  // namespace synth

Json synthGroundTruth(const SynthParams& params, std::vector<std::vector<SynthVesselMask>>* masksOut,
                      Progress& progress) {
  const synth::TissueBlock block(params);
  synth::GroundTruthBuilder builder(block);
  for (int i = 0; i < params.sections; ++i) {
    progress.report(ProgressStage::GroundTruth, i, params.sections, synth::sectionName(i));
    const synth::SectionModel m(block, i);
    std::vector<SynthVesselMask> masks;
    builder.addSection(m, masks);
    if (masksOut) masksOut->push_back(std::move(masks));
  }
  return builder.finish();
}

cv::Mat renderSynthRegion(const SynthParams& params, int section, const cv::Rect& rect) {
  const synth::TissueBlock block(params);
  const synth::SectionModel m(block, section);
  cv::Mat rgb;
  synth::renderSection(m, rect, rgb);
  return rgb;
}

}  // namespace wsi
