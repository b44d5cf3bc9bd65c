#pragma once
// The 3D vessel: the registered lumen masks of one ROI stacked into a volume, its surface extracted
// (discrete flying edges), smoothed (windowed sinc), decimated to an interactive size, with normals.
// No rendering here: ui/vessel3d shows the vtkPolyData, wsistack-cli mesh writes it.
//
// Coordinates are µm in the reference slide's level-0 frame (y down, as in the slide): mask pixel
// (col,row) of section k is a voxel centred at x = (box0.x + (col+0.5)·downsample)·mppX,
// y = (box0.y + (row+0.5)·downsample)·mppY (mpp 0 = unknown: 1 µm per level-0 px),
// z = k · sectionThicknessUm · zScale. The surface lies on the voxel faces (before smoothing), so a
// tube through N sections is N · thickness · zScale long. Volumes larger than ~64 M voxels (after
// cropping to the lumen's bounding box) are built from masks reduced in x/y by an integer factor.
#include <string>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/lumen/RegisteredMasks.h"

namespace wsi {

// The steps of buildVesselSurface, reported by name as the detail of ProgressStage::Mesh.
enum class MeshStep { StackingMasks, Surface, Smoothing, Decimation, Normals };
template <>
struct EnumNames<MeshStep> {
  static constexpr std::pair<MeshStep, std::string_view> names[] = {{MeshStep::StackingMasks, "stacking masks"},
                                                                    {MeshStep::Surface, "surface"},
                                                                    {MeshStep::Smoothing, "smoothing"},
                                                                    {MeshStep::Decimation, "decimation"},
                                                                    {MeshStep::Normals, "normals"}};
};

struct MeshParams {
  double sectionThicknessUm = 4;   // distance between consecutive sections (paper: 4 µm)
  double zScale = 1;               // presentation factor on z (the paper compresses z); 1 = true scale
  int smoothingIterations = 20;    // windowed sinc iterations (0 = no smoothing)
  double smoothingPassBand = 0.1;  // windowed sinc pass band, (0, 2]; smaller = smoother
  int maxTriangles = 100000;       // decimated down to at most this many triangles (0 = no limit)
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(MeshParams, sectionThicknessUm, zScale, smoothingIterations,
                                                smoothingPassBand, maxTriangles)

// The closed lumen surface (triangles with point normals). Sections with an empty Mat count as
// empty lumen. Returns an empty vtkPolyData (no points) when no section has any lumen pixel.
// Throws UsageError for invalid params or masks of the wrong size/type, Cancelled.
vtkSmartPointer<vtkPolyData> buildVesselSurface(const RegisteredMasks& masks, const MeshParams& params,
                                                Progress& progress);

// Field-data array (one double) that buildVesselSurface attaches: the z distance of two sections in
// µm (thickness × zScale). Kept by .vtp files; meshStats uses it for the centre line when present.
constexpr const char* kSectionSpacingArray = "WsiSectionSpacingUm";

struct MeshStats {
  double volumeUm3 = 0;  // enclosed volume (vtkMassProperties), µm³ (z scaled by zScale)
  double lengthUm = 0;   // centre line: area-weighted facet centroids of z-slabs (one section thick), joined
  double areaUm2 = 0;    // surface area
  long triangles = 0;
};
// Works on any triangle surface (also one read back from a file); zeros for an empty one.
MeshStats meshStats(vtkPolyData* mesh);

// Writes .stl (binary), .ply (binary), .vtp (XML, compressed) or .obj by the path's extension
// (case-insensitive). UsageError for another extension, IoError naming the path when writing fails.
void writeMesh(vtkPolyData* mesh, const std::string& path);
// Reads the same formats; IoError naming the path when the file is missing, unreadable or empty.
vtkSmartPointer<vtkPolyData> readMesh(const std::string& path);

}  // namespace wsi
