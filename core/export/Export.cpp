#include "core/export/Export.h"

#include <chrono>
#include <filesystem>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/export/ExportSteps.h"

namespace wsi {
namespace {

using namespace exportdetail;

std::vector<const RegisteredMasks*> selectMasks(const ExportInput& in, const std::string& roi) {
  std::vector<const RegisteredMasks*> out;
  for (const auto& m : in.masks)
    if (roi.empty() || m.roiName == roi) out.push_back(&m);
  if (out.empty())
    throw UsageError("export", roi.empty() ? "no lumen masks to export (segment or import them first)"
                                           : "no lumen masks for ROI '" + roi + "'");
  return out;
}

std::vector<int> selectRois(const ExportInput& in, const std::string& roi) {
  if (!roi.empty()) return {roiIndex(in.transforms.rois, roi)};
  std::vector<int> all;
  for (size_t r = 0; r < in.transforms.rois.size(); ++r) all.push_back(int(r));
  return all;
}

void dispatch(Context& c, ExportKind kind) {
  const std::string& roi = c.params.roi;
  switch (kind) {
    case ExportKind::RoiStack: return writeRoiStack(c, roiIndex(c.input.transforms.rois, roi));
    case ExportKind::WholeStack: return writeWholeStack(c);
    case ExportKind::Transforms:
      if (c.input.transformsJson.is_null()) throw UsageError("export", "no transforms to export");
      c.folder.writeText("transforms.json", dumpJson(c.input.transformsJson));
      return;
    case ExportKind::Elastix: return writeElastix(c, selectRois(c.input, roi));
    case ExportKind::Field: return writeFieldFiles(c);
    case ExportKind::Masks:
      for (const RegisteredMasks* m : selectMasks(c.input, roi)) writeMaskStack(c, *m);
      return;
    case ExportKind::Dice: return writeDiceCsv(c, selectMasks(c.input, roi));
    case ExportKind::GeoJson: {
      std::vector<const RegisteredMasks*> masks;  // optional: without masks, the ROI boxes only
      for (const auto& m : c.input.masks)
        if (roi.empty() || m.roiName == roi) masks.push_back(&m);
      return writeGeoJsonFiles(c, selectRois(c.input, roi), masks);
    }
  }
}

}  // namespace

int roiIndex(const std::vector<RoiSpec>& rois, const std::string& name) {
  if (rois.empty()) throw UsageError("export", "the registration has no ROI");
  if (name.empty()) return 0;
  std::string names;
  for (size_t r = 0; r < rois.size(); ++r) {
    if (rois[r].name == name) return int(r);
    names += (names.empty() ? "" : ", ") + rois[r].name;
  }
  throw UsageError("--roi", "no ROI named '" + name + "' (the registration has: " + names + ")");
}

ExportInput exportInputFrom(const StackRegistration& reg, const RegistrationParams& params) {
  ExportInput in;
  in.transformsJson = transformsToJson(reg, params);
  in.transforms = storedTransforms(reg);
  in.inputs = reg.files;
  return in;
}

ExportInput exportInputFromFolder(const std::string& registrationDir) {
  namespace fs = std::filesystem;
  const std::string path = (fs::path(registrationDir) / "transforms.json").string();
  ExportInput in;
  in.transformsJson = readJsonFile(path);
  in.transforms = transformsFromJson(in.transformsJson, path);
  in.inputs = in.transforms.files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(registrationDir, ec)) in.inputs.push_back(e.path().string());
  return in;
}

ExportResult runExport(const ExportInput& input, const ExportParams& params, const std::string& outDir,
                       Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  check::throwIfInvalid(params.validate(), "export parameters");
  const ExportKind kind = params.kind;
  if (input.transforms.files.empty()) throw UsageError("export", "the registration has no slices");
  if (kind == ExportKind::Masks || kind == ExportKind::Dice) selectMasks(input, params.roi);  // before any file
  if (kind == ExportKind::RoiStack) roiIndex(input.transforms.rois, params.roi);
  OutputFolder folder(outDir, params.force, input.inputs);
  ExportResult result;
  Context c{input, params, folder, progress, result};
  dispatch(c, kind);
  progress.check();
  result.files = folder.commit();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace exportdetail {

std::string stackFileName(const std::string& base, const ExportParams& p) {
  return base + (p.format == StackFormat::OmeTiff ? ".ome.tif" : ".tif");
}

std::string safeName(const std::string& name) {
  std::string s;
  for (char ch : name) s += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
  return s.empty() ? "roi" : s;
}

}  // namespace exportdetail
}  // namespace wsi
