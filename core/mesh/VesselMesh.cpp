#include "core/mesh/VesselMesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <vtkCleanPolyData.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"

namespace wsi {

std::vector<std::string> MeshParams::validate() const {
  std::vector<std::string> p;
  check::range(p, "sectionThicknessUm", sectionThicknessUm, 1e-3, 1e4);
  check::range(p, "zScale", zScale, 1e-3, 1e3);
  check::range(p, "smoothingIterations", smoothingIterations, 0, 1000);
  check::range(p, "smoothingPassBand", smoothingPassBand, 1e-4, 2.0);
  check::range(p, "maxTriangles", maxTriangles, 0, 100000000);
  return p;
}

namespace {

constexpr double kMaxVoxels = 64e6;

// The union bounding box of the lumen pixels of every section (empty rect = no lumen at all).
cv::Rect lumenBounds(const RegisteredMasks& masks) {
  const cv::Size size = masks.maskSize();
  cv::Rect box;
  for (size_t k = 0; k < masks.sections.size(); ++k) {
    const cv::Mat& m = masks.sections[k];
    if (m.empty()) continue;
    if (m.size() != size || m.type() != CV_8UC1)
      throw UsageError("mesh", "mask of section " + std::to_string(k + 1) + " is " + std::to_string(m.cols) + "x" +
                                   std::to_string(m.rows) + " (type " + std::to_string(m.type()) + "), expected " +
                                   std::to_string(size.width) + "x" + std::to_string(size.height) + " CV_8UC1");
    const cv::Rect r = cv::boundingRect(m);
    if (r.area() > 0) box = box.area() > 0 ? (box | r) : r;
  }
  return box;
}

// The volume: one voxel layer of 0 around the cropped masks so that the surface closes.
vtkSmartPointer<vtkImageData> stackVolume(const RegisteredMasks& masks, const cv::Rect& crop, int reduce,
                                          const MeshParams& params) {
  const double mppX = masks.mppX > 0 ? masks.mppX : 1.0, mppY = masks.mppY > 0 ? masks.mppY : 1.0;
  const int w = (crop.width + reduce - 1) / reduce + 2, h = (crop.height + reduce - 1) / reduce + 2;
  const int n = int(masks.sections.size()) + 2;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, n);
  const double ds = masks.downsample * reduce;
  image->SetSpacing(ds * mppX, ds * mppY, params.sectionThicknessUm * params.zScale);
  // Voxel (1,1,1) is the centre of the crop's first (reduced) pixel in section 0.
  image->SetOrigin((masks.box0.x + crop.x * masks.downsample + 0.5 * ds) * mppX - ds * mppX,
                   (masks.box0.y + crop.y * masks.downsample + 0.5 * ds) * mppY - ds * mppY,
                   -params.sectionThicknessUm * params.zScale);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxels = static_cast<unsigned char*>(image->GetScalarPointer());
  std::memset(voxels, 0, size_t(w) * h * n);
  for (size_t k = 0; k < masks.sections.size(); ++k) {
    const cv::Mat& m = masks.sections[k];
    if (m.empty()) continue;
    cv::Mat part = m(crop);
    if (reduce > 1) cv::resize(part, part, cv::Size(w - 2, h - 2), 0, 0, cv::INTER_AREA);
    unsigned char* slice = voxels + size_t(k + 1) * w * h;
    for (int y = 0; y < part.rows; ++y) {
      const uchar* row = part.ptr<uchar>(y);
      for (int x = 0; x < part.cols; ++x) slice[size_t(y + 1) * w + x + 1] = row[x] >= 128 ? 1 : 0;
    }
  }
  return image;
}

vtkSmartPointer<vtkPolyData> extractSurface(vtkImageData* volume) {
  auto fe = vtkSmartPointer<vtkDiscreteFlyingEdges3D>::New();
  fe->SetInputData(volume);
  fe->SetValue(0, 1);
  fe->ComputeNormalsOff();
  fe->ComputeGradientsOff();
  fe->ComputeScalarsOff();
  fe->Update();
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputConnection(fe->GetOutputPort());
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(tri->GetOutputPort());
  clean->Update();
  return clean->GetOutput();
}

vtkSmartPointer<vtkPolyData> smooth(vtkPolyData* surface, const MeshParams& params) {
  if (params.smoothingIterations <= 0) return surface;
  auto ws = vtkSmartPointer<vtkWindowedSincPolyDataFilter>::New();
  ws->SetInputData(surface);
  ws->SetNumberOfIterations(params.smoothingIterations);
  ws->SetPassBand(params.smoothingPassBand);
  ws->BoundarySmoothingOff();
  ws->FeatureEdgeSmoothingOff();
  ws->NonManifoldSmoothingOn();
  ws->NormalizeCoordinatesOn();
  ws->Update();
  return ws->GetOutput();
}

vtkSmartPointer<vtkPolyData> decimate(vtkPolyData* surface, const MeshParams& params) {
  const vtkIdType cells = surface->GetNumberOfPolys();
  if (params.maxTriangles <= 0 || cells <= params.maxTriangles) return surface;
  auto qd = vtkSmartPointer<vtkQuadricDecimation>::New();
  qd->SetInputData(surface);
  // A little below the target: quadric decimation stops near, not exactly at, the reduction.
  qd->SetTargetReduction(std::clamp(1.0 - 0.98 * params.maxTriangles / double(cells), 0.0, 1.0));
  qd->VolumePreservationOn();
  qd->Update();
  return qd->GetOutput();
}

vtkSmartPointer<vtkPolyData> withNormals(vtkPolyData* surface) {
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(surface);
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->Update();
  return normals->GetOutput();
}

}  // namespace

vtkSmartPointer<vtkPolyData> buildVesselSurface(const RegisteredMasks& masks, const MeshParams& params,
                                                Progress& progress) {
  check::throwIfInvalid(params.validate(), "mesh parameters");
  if (!(masks.downsample > 0)) throw UsageError("mesh", "mask downsample must be > 0");
  const int steps = 5;
  progress.report(ProgressStage::Mesh, 0, steps, toString(MeshStep::StackingMasks));
  const cv::Rect crop = lumenBounds(masks);
  if (crop.area() == 0) return vtkSmartPointer<vtkPolyData>::New();
  const double voxels = double(crop.width) * crop.height * double(masks.sections.size() + 2);
  const int reduce = std::max(1, int(std::ceil(std::sqrt(voxels / kMaxVoxels))));
  vtkSmartPointer<vtkImageData> volume = stackVolume(masks, crop, reduce, params);
  progress.report(ProgressStage::Mesh, 1, steps, toString(MeshStep::Surface));
  vtkSmartPointer<vtkPolyData> surface = extractSurface(volume);
  volume = nullptr;
  progress.report(ProgressStage::Mesh, 2, steps, toString(MeshStep::Smoothing));
  surface = smooth(surface, params);
  progress.report(ProgressStage::Mesh, 3, steps, toString(MeshStep::Decimation));
  surface = decimate(surface, params);
  progress.report(ProgressStage::Mesh, 4, steps, toString(MeshStep::Normals));
  surface = withNormals(surface);
  auto spacing = vtkSmartPointer<vtkDoubleArray>::New();
  spacing->SetName(kSectionSpacingArray);
  spacing->InsertNextValue(params.sectionThicknessUm * params.zScale);
  surface->GetFieldData()->AddArray(spacing);
  progress.report(ProgressStage::Mesh, steps, steps);
  return surface;
}

}  // namespace wsi
