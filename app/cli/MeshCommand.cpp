// wsistack-cli mesh: registered lumen masks -> closed vessel surface (STL, PLY, VTP, OBJ).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/lumen/MaskFolder.h"
#include "core/mesh/VesselMesh.h"

namespace wsi::cli {
namespace {
namespace fs = std::filesystem;

struct MeshOptions {
  std::string masks, roi, out, paramsFile;
  std::optional<double> thickness, zScale, passBand;
  std::optional<int> smoothing, maxTriangles;
  bool force = false, quiet = false;
};

// A mask folder itself, or the ROI's subfolder of a `lumen --out` folder (the only one, or --roi).
std::string maskFolder(const MeshOptions& o) {
  const std::vector<std::string> found =
      maskFolders(o.masks, o.roi.empty() ? std::vector<std::string>{} : std::vector{o.roi});
  if (found.size() == 1) return found.front();
  std::string names;
  for (const auto& f : found) names += (names.empty() ? "" : ", ") + fs::path(f).filename().string();
  throw UsageError("--roi", "several ROIs in " + o.masks + " (" + names + "): choose one with --roi");
}

MeshParams collectParams(const MeshOptions& o) {
  MeshParams p;
  if (!o.paramsFile.empty()) p = paramsFromJson<MeshParams>(readJsonFile(o.paramsFile), o.paramsFile);
  // Options given on the command line win over the file.
  if (o.thickness) p.sectionThicknessUm = *o.thickness;
  if (o.zScale) p.zScale = *o.zScale;
  if (o.smoothing) p.smoothingIterations = *o.smoothing;
  if (o.passBand) p.smoothingPassBand = *o.passBand;
  if (o.maxTriangles) p.maxTriangles = *o.maxTriangles;
  check::throwIfInvalid(p.validate(), o.paramsFile.empty() ? "mesh parameters" : o.paramsFile);
  return p;
}

void checkOutput(const MeshOptions& o) {
  std::string ext = fs::path(o.out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".stl" && ext != ".ply" && ext != ".vtp" && ext != ".obj")
    throw UsageError(o.out, "unknown mesh format \"" + ext + "\" (use .stl, .ply, .vtp or .obj)");
  std::error_code ec;
  if (fs::exists(o.out, ec) && !o.force) throw UsageError(o.out, "output file exists (use --force to overwrite)");
}

void run(const MeshOptions& o) {
  const MeshParams params = collectParams(o);
  checkOutput(o);
  const RegisteredMasks masks = readMaskFolder(maskFolder(o));
  ConsoleProgress sink(o.quiet);
  Progress progress(&sink, &cancelToken());
  vtkSmartPointer<vtkPolyData> mesh = buildVesselSurface(masks, params, progress);
  if (mesh->GetNumberOfPoints() == 0) throw UsageError(o.masks, "no lumen in any section: nothing to mesh");
  const MeshStats s = meshStats(mesh);
  writeMesh(mesh, o.out);
  // Plain decimals, never e-notation: mm^3 with three significant digits however small.
  const double mm3 = s.volumeUm3 * 1e-9;
  const int mm3Digits = mm3 > 0 ? std::clamp(2 - int(std::floor(std::log10(mm3))), 0, 15) : 0;
  std::printf("ROI %s: %ld triangles, %lld points; volume %.0f um^3 (%.*f mm^3), length %.1f um, area %.0f um^2\n",
              masks.roiName.c_str(), s.triangles, static_cast<long long>(mesh->GetNumberOfPoints()), s.volumeUm3,
              mm3Digits, mm3, s.lengthUm, s.areaUm2);
  if (masks.mppX <= 0 || masks.mppY <= 0)
    std::printf("note: the slides give no um per px: 1 um per level-0 px was taken in x and y (z: --thickness)\n");
  std::printf("wrote %s\n", o.out.c_str());
}

}  // namespace

void addMeshCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("mesh", "3D vessel surface from registered lumen masks (STL, PLY, VTP, OBJ)");
  auto o = std::make_shared<MeshOptions>();
  cmd->add_option("--masks", o->masks, "Mask folder (masks.json) or a 'lumen --out' folder")->required();
  cmd->add_option("--roi", o->roi, "ROI subfolder when the folder holds several");
  cmd->add_option("--out", o->out, "Mesh file: .stl, .ply, .vtp or .obj")->required();
  cmd->add_option("--thickness", o->thickness, "Section thickness in um (default 4)");
  cmd->add_option("--z-scale", o->zScale, "Factor on z, for presentation (default 1)");
  cmd->add_option("--smoothing", o->smoothing, "Windowed sinc iterations, 0 = none (default 20)");
  cmd->add_option("--pass-band", o->passBand, "Windowed sinc pass band (default 0.1)");
  cmd->add_option("--max-triangles", o->maxTriangles, "Decimate to at most this many, 0 = no limit (default 100000)");
  cmd->add_option("--params", o->paramsFile, "Mesh parameters (JSON, MeshParams keys)");
  cmd->add_flag("--force", o->force, "Overwrite the output file");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
