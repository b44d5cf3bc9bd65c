#include "core/vessel/VesselSuggest.h"

#include <algorithm>
#include <cmath>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/vessel/LumenCandidates.h"

namespace wsi {

std::vector<std::string> SuggestParams::validate() const {
  std::vector<std::string> out;
  check::range(out, "minRadiusUm", minRadiusUm, 0.0, 1e5);
  check::range(out, "minRadiusPx", minRadiusPx, 1.0, 1e6);
  check::range(out, "maxRadiusFraction", maxRadiusFraction, 1e-3, 1.0);
  check::range(out, "maxCount", maxCount, 1, 10000);
  check::range(out, "minScore", minScore, 0.0, 1.0);
  check::range(out, "pxPerMinRadius", pxPerMinRadius, 1.0, 64.0);
  check::range(out, "maxAnalysisSide", maxAnalysisSide, 128, 32768);
  check::range(out, "paleFraction", paleFraction, 0.05, 0.95);
  check::range(out, "enclosedLevels", enclosedLevels, 0, 16);
  check::range(out, "roiScale", roiScale, 1.0, 100.0);
  check::range(out, "minRoiSidePx", minRoiSidePx, 1, 1000000);
  return out;
}

namespace {

double ramp(double v, double lo, double hi) { return std::clamp((v - lo) / (hi - lo), 0.0, 1.0); }

VesselSuggestion scored(const LumenCandidate& c, double ds, double minRadiusPx) {
  VesselSuggestion s;
  s.centre0 = {c.centre.x * ds + 0.5 * (ds - 1), c.centre.y * ds + 0.5 * (ds - 1)};
  s.radiusPx = c.radius * ds;
  s.shape = ramp(c.aspect, 0.08, 0.30);
  s.depth = ramp(c.depth, 0.55, 0.85);
  s.wall = ramp(c.wallContrast, 1.0, 1.6);
  s.content = ramp(c.content, 0.0, 0.2) * s.depth;  // a core inside a glass-like lumen, not speckle in tissue
  s.smoothness = ramp(c.jaggedness, 1.45, 1.15);
  s.size = ramp(std::log(std::max(s.radiusPx, 1e-9) / minRadiusPx), 0.0, std::log(10.0));
  s.enclosed = c.enclosed;
  s.filled = c.enclosed && c.content >= 0.3;
  if (c.enclosed) {
    // Full of plasma and red cells, a lumen is told from a pocket of paler tissue only by its wall:
    // denser than the tissue around, and convex (its inner edge follows the red cells and the wall's
    // texture, so convexity rather than the outline's raggedness).
    s.smoothness = ramp(c.solidity, 0.7, 0.9);
    s.score = s.shape * s.wall * s.smoothness * (0.5 + 0.5 * s.size);
  } else
    s.score = s.shape * s.depth * std::sqrt(std::max(s.smoothness, s.content)) *
              (0.5 + 0.5 * std::max(s.wall, s.content)) * (0.5 + 0.5 * s.size);
  return s;
}

cv::Rect roiBox(const VesselSuggestion& s, cv::Size size0, const SuggestParams& p) {
  const int side = std::max(p.minRoiSidePx, int(std::lround(p.roiScale * 2 * s.radiusPx)));
  const cv::Rect box(int(std::lround(s.centre0.x - side / 2.0)), int(std::lround(s.centre0.y - side / 2.0)), side,
                     side);
  return box & cv::Rect(0, 0, size0.width, size0.height);
}

}  // namespace

SuggestResult suggestVesselsInImage(const cv::Mat& rgb, double downsample, cv::Size size0, double minRadiusPx,
                                    const SuggestParams& params, Progress& progress) {
  check::throwIfInvalid(params.validate(), "suggestion parameters");
  SuggestResult r;
  r.downsample = downsample;
  r.minRadiusPx = minRadiusPx;
  progress.report(ProgressStage::Suggest, 1, 3, "candidate lumens");
  CandidateOptions opt;
  opt.minRadius = minRadiusPx / downsample;
  opt.maxRadius = params.maxRadiusFraction * std::min(size0.width, size0.height) / downsample;
  opt.paleFraction = params.paleFraction;
  opt.enclosedLevels = params.enclosedLevels;
  const std::vector<LumenCandidate> cands = findLumenCandidates(rgb, opt);
  r.candidates = int(cands.size());
  progress.report(ProgressStage::Suggest, 2, 3, "ranking");
  std::vector<VesselSuggestion> all;
  for (const auto& c : cands) all.push_back(scored(c, downsample, minRadiusPx));
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  for (auto& s : all) {
    if (s.score < params.minScore || int(r.suggestions.size()) >= params.maxCount) break;
    const bool duplicate = std::any_of(r.suggestions.begin(), r.suggestions.end(), [&](const VesselSuggestion& k) {
      return cv::norm(k.centre0 - s.centre0) < std::max(k.radiusPx, s.radiusPx);
    });
    if (duplicate) continue;
    s.box0 = roiBox(s, size0, params);
    s.name = "s" + std::to_string(r.suggestions.size() + 1);
    r.suggestions.push_back(s);
  }
  progress.report(ProgressStage::Suggest, 3, 3);
  return r;
}

SuggestResult suggestVessels(const SlideSource& slide, const SuggestParams& params, Progress& progress) {
  check::throwIfInvalid(params.validate(), "suggestion parameters");
  double minRadiusPx = params.minRadiusPx;
  if (params.minRadiusUm > 0) {
    if (!slide.mppX()) throw UsageError(slide.path(), "the slide does not say its um/px: give the radius in px");
    minRadiusPx = params.minRadiusUm / *slide.mppX();
  }
  const cv::Size size0 = slide.levelSize(0);
  const double longSide = std::max(size0.width, size0.height);
  double ds = std::max(1.0, minRadiusPx / params.pxPerMinRadius);
  std::vector<std::string> notes;
  if (longSide / ds > params.maxAnalysisSide) {
    ds = longSide / params.maxAnalysisSide;
    const double found = ds * params.pxPerMinRadius;
    notes.push_back("the slide is large: lumens below a radius of about " + check::num(std::round(found)) +
                    " px are not sought (analysis at 1/" + check::num(std::round(ds * 10) / 10) + ")");
    minRadiusPx = std::max(minRadiusPx, found);
  }
  progress.report(ProgressStage::Suggest, 0, 3, "reading the slide");
  const cv::Mat rgb = slide.readRegionAt(ds, cv::Rect(0, 0, size0.width, size0.height));
  const double actual = double(size0.width) / rgb.cols;  // readRegionAt rounds the size
  SuggestResult r = suggestVesselsInImage(rgb, actual, size0, minRadiusPx, params, progress);
  r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
  return r;
}

Json suggestionsToJson(const SuggestResult& r) {
  Json arr = Json::array();
  for (const auto& s : r.suggestions)
    arr.push_back({{"name", s.name},
                   {"box", rectToJson(s.box0)},
                   {"score", s.score},
                   {"centre", {s.centre0.x, s.centre0.y}},
                   {"radius_px", s.radiusPx},
                   {"found_as", s.enclosed ? "enclosed" : "pale"},
                   {"filled", s.filled},
                   {"parts",
                    {{"shape", s.shape},
                     {"depth", s.depth},
                     {"wall", s.wall},
                     {"content", s.content},
                     {"smoothness", s.smoothness},
                     {"size", s.size}}}});
  return {{"format", "wsistack-suggestions"}, {"downsample", r.downsample}, {"min_radius_px", r.minRadiusPx},
          {"candidates", r.candidates},       {"suggestions", arr},         {"notes", r.notes}};
}

}  // namespace wsi
