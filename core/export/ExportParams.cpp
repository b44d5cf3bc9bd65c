#include "core/export/ExportParams.h"

#include <array>
#include <cmath>
#include <utility>

#include "core/common/Error.h"

namespace wsi {
namespace {

constexpr std::array<std::pair<ExportKind, const char*>, 7> kKinds{{{ExportKind::RoiStack, "roi-stack"},
                                                                     {ExportKind::WholeStack, "whole-stack"},
                                                                     {ExportKind::Transforms, "transforms"},
                                                                     {ExportKind::Elastix, "elastix"},
                                                                     {ExportKind::Masks, "masks"},
                                                                     {ExportKind::Dice, "dice"},
                                                                     {ExportKind::GeoJson, "geojson"}}};
constexpr std::array<std::pair<StackFormat, const char*>, 2> kFormats{
    {{StackFormat::ImageJTiff, "tiff"}, {StackFormat::OmeTiff, "ome-tiff"}}};
constexpr std::array<std::pair<ElastixUnit, const char*>, 3> kUnits{
    {{ElastixUnit::Pixel, "px"}, {ElastixUnit::Micrometre, "um"}, {ElastixUnit::Millimetre, "mm"}}};

template <class E, size_t N>
E parse(const std::array<std::pair<E, const char*>, N>& table, const std::string& s, const char* what) {
  std::string allowed;
  for (const auto& [e, name] : table) {
    if (s == name) return e;
    allowed += (allowed.empty() ? "" : ", ") + std::string(name);
  }
  throw UsageError(what, "unknown value '" + s + "' (one of " + allowed + ")");
}

template <class E, size_t N>
std::string name(const std::array<std::pair<E, const char*>, N>& table, E value) {
  for (const auto& [e, n] : table)
    if (e == value) return n;
  return "?";
}

}  // namespace

ExportKind exportKindFromString(const std::string& s) { return parse(kKinds, s, "export kind"); }
std::string toString(ExportKind k) { return name(kKinds, k); }
StackFormat stackFormatFromString(const std::string& s) { return parse(kFormats, s, "export format"); }
std::string toString(StackFormat f) { return name(kFormats, f); }
ElastixUnit elastixUnitFromString(const std::string& s) { return parse(kUnits, s, "elastix unit"); }
std::string toString(ElastixUnit u) { return name(kUnits, u); }

std::vector<std::string> ExportParams::validate() const {
  std::vector<std::string> problems;
  auto tryParse = [&](auto fn, const std::string& v) {
    try {
      fn(v);
    } catch (const UsageError& e) {
      problems.push_back(e.subject() + ": " + e.reason());
    }
  };
  tryParse(exportKindFromString, kind);
  tryParse(stackFormatFromString, format);
  tryParse(elastixUnitFromString, elastixUnit);
  if (!(std::isfinite(downsample) && downsample >= 1 && downsample <= 4096))
    problems.push_back("downsample: must be in [1, 4096], got " + std::to_string(downsample));
  if (!(std::isfinite(sectionThicknessUm) && sectionThicknessUm > 0))
    problems.push_back("sectionThicknessUm: must be > 0, got " + std::to_string(sectionThicknessUm));
  if (!(std::isfinite(bandMegabytes) && bandMegabytes > 0))
    problems.push_back("bandMegabytes: must be > 0, got " + std::to_string(bandMegabytes));
  if (blockColumns < 16) problems.push_back("blockColumns: must be >= 16, got " + std::to_string(blockColumns));
  return problems;
}

}  // namespace wsi
