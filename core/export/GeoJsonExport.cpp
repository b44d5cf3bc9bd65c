// The "geojson" export: per section, the ROI boxes and the lumen outlines mapped back onto that
// section's original slide, one FeatureCollection per slide for QuPath (see GeoJson.h).
#include <filesystem>
#include <map>

#include "core/common/Error.h"
#include "core/export/ExportSteps.h"
#include "core/export/GeoJson.h"

namespace wsi::exportdetail {
namespace {

// One file name per slide; two slides of the same stem (in different folders) get -2, -3, …
std::vector<std::string> fileNames(const std::vector<std::string>& files) {
  std::map<std::string, int> seen;
  std::vector<std::string> out;
  for (const auto& f : files) {
    const std::string stem = safeName(std::filesystem::path(f).stem().string());
    const int n = ++seen[stem];
    out.push_back(stem + (n > 1 ? "-" + std::to_string(n) : "") + ".geojson");
  }
  return out;
}

}  // namespace

void writeGeoJsonFiles(Context& c, const std::vector<int>& rois, const std::vector<const RegisteredMasks*>& masks) {
  const StackTransforms& t = c.input.transforms;
  const size_t n = t.files.size();
  for (const RegisteredMasks* m : masks)
    if (m->sections.size() != n)
      throw UsageError("export", "the masks of ROI '" + m->roiName + "' have " + std::to_string(m->sections.size()) +
                                     " sections, the registration " + std::to_string(n));
  const std::vector<std::string> names = fileNames(t.files);
  for (size_t k = 0; k < n; ++k) {
    c.progress.report(ProgressStage::GeoJson, int(k), int(n), t.files[k]);
    std::vector<GeoFeature> features;
    for (int r : rois) {
      const RoiSpec& roi = t.rois[size_t(r)];
      const Transform& toRef = t.finalToRef[size_t(r)][k];
      features.push_back({roi.name, kRoiClass, {boxOnSlide(roi.box0, toRef)}, 0x1f77b4});
      for (const RegisteredMasks* m : masks) {
        if (m->roiName != roi.name) continue;
        auto outlines = maskOutlinesOnSlide(*m, m->sections[k], toRef);
        if (!outlines.empty()) features.push_back({roi.name + " lumen", kLumenClass, std::move(outlines), 0xffd700});
      }
    }
    c.folder.writeText(names[k], dumpJson(geoJsonToJson(features)));
    c.progress.check();
  }
  c.progress.report(ProgressStage::GeoJson, int(n), int(n));
}

}  // namespace wsi::exportdetail
