#pragma once
// The work behind the 3D view, run on a worker thread: the surface of every ROI's registered
// lumen masks (core/mesh), and for before/after the surface of the same masks with identity
// transforms (each mask moved back into its own slice's frame). Never throws: errors and
// cancellation are part of the result, which is handed to the GUI thread as an immutable value.
#include <memory>
#include <string>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "core/common/Progress.h"
#include "core/common/Transform.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/mesh/VesselMesh.h"

namespace wsi::ui {

// The registered ROI image of one section, placed where the mesh puts that section.
struct PlaneImage {
  cv::Mat rgb;        // RGB CV_8UC3, empty when the slide could not be read
  cv::Rect2d rectUm;  // x/y extent in mesh coordinates (µm)
  double zUm = 0;     // the section's height in the mesh (z-scale 1)
};

struct RoiMesh {
  std::string roiName;
  vtkSmartPointer<vtkPolyData> mesh;  // never modified after the job
  MeshStats stats;
  std::vector<PlaneImage> planes;  // registered mesh only, when asked for
};

struct VesselMeshes {
  std::vector<RoiMesh> registered;
  std::vector<RoiMesh> unregistered;  // empty without a registration
  std::string error;                  // empty when everything was built
  bool cancelled = false;
  double seconds = 0;
};

struct VesselMeshInput {
  std::vector<RegisteredMasks> masks;         // deep copies: the GUI may edit its own
  std::vector<std::vector<Transform>> toRef;  // [i] slice -> reference of masks[i]; empty = none
  MeshParams params;
  std::vector<std::string> files;  // the registered slices, for the section planes
  bool planes = false;             // also render each section's registered ROI image
  int planeMaxSide = 256;          // px of the longer side of a plane image
};

// Copies the masks and finds each ROI's transforms in the registration by name (then by order).
VesselMeshInput makeMeshInput(const std::vector<RegisteredMasks>& masks, const std::vector<std::string>& roiNames,
                              const std::vector<std::vector<Transform>>& finalToRef, const MeshParams& params);

// The masks "before registration": section k shows its own slice at the ROI box, i.e.
// U_k(P) = M_k(T_k · P) for a reference level-0 point P (M_k is the registered mask, T_k slice k
// -> reference). Sections without a transform or mask stay empty.
RegisteredMasks unregisteredMasks(const RegisteredMasks& registered, const std::vector<Transform>& toRef);

// Section planes of one ROI: renderWarped of every slice at a downsample that keeps the image at
// most `maxSide` px. A slice that cannot be read gets an empty image.
std::vector<PlaneImage> sectionPlanes(const RegisteredMasks& masks, const std::vector<Transform>& toRef,
                                      const std::vector<std::string>& files, const MeshParams& params, int maxSide,
                                      Progress& progress);

std::shared_ptr<const VesselMeshes> buildVesselMeshes(const VesselMeshInput& input, Progress& progress);

}  // namespace wsi::ui
