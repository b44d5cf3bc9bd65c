#pragma once
// Distance from every lumen voxel centre to the nearest non-lumen voxel centre, exact Euclidean
// with the grid's own spacing in x, y and z. Outside the grid counts as lumen: where the data ends
// (an open face) the vessel goes on, and every closed face has a background margin
// (LumenVolume.h), so the distance there is the wall's.
//
// Written by hand: OpenCV's distanceTransform is 2D only and VTK's vtkImageEuclideanDistance is in
// the VTK-free core's way; this is the separable lower-envelope algorithm of Felzenszwalb and
// Huttenlocher ("Distance Transforms of Sampled Functions", Theory of Computing 8, 2012), one pass
// per axis.
#include <vector>

#include <Eigen/Core>

#include "core/vessel/LumenVolume.h"

namespace wsi {

// Analysis units; 0 outside the lumen.
std::vector<float> lumenDistance(const LumenVolume& vol);

// Trilinear interpolation of a voxel field at `p` (analysis units), clamped to the grid.
double sampleField(const VoxelGrid& g, const std::vector<float>& field, const Eigen::Vector3d& p);

}  // namespace wsi
