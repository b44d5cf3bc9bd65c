#pragma once
// The merged field (issue 14): per section, one smooth deformation into the reference frame that
// equals each ROI's transform over its box, falls back to the whole-tissue transform far from every
// box and blends in between. docs/merged-field.md describes the construction and its limits.
//
// The field is held as the backward map reference -> section (what resampling and transformix
// need): g(y) = W⁻¹(y) + d(y), W the whole-tissue transform, d a residual sampled on a coarse grid
// of the reference frame (bilinear between nodes, node lines on every box edge). Over a box d is the
// ROI's own residual A⁻¹(y) − W⁻¹(y) (to a fraction ρ²/reach² at its edge); outside every box it is
// an inverse-distance blend of the boxes' residuals (each taken at the nearest point of its box),
// pulled back to 0 with the distance `reach`; where boxes overlap, a blend weighted by the depth
// into each (overlapping boxes cannot all have their own transform there).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Transform.h"
#include "core/register/StackTransforms.h"

namespace wsi {

struct FieldParams {
  // Level-0 px from a box at which its pull has fallen to half (for confidence 1; reach·√c for
  // confidence c); 0 = reachFraction × the diagonal of the reference slide.
  double reachPx = 0;
  double reachFraction = 0.1;
  // ρ: the width over which boxes hand over at their edges (at most reach / 16). A neighbouring box
  // e px away keeps a share ρ²/(ρ² + e²) at a box's edge; a fold doubles it (up to reach / 16).
  double edgePx = 8;
  double gridStepPx = 32;      // node spacing of the stored residual (level-0 px of the reference)
  double minConfidence = 0.0;  // placements below this do not pull the field (flagged pairs never do)
  double minJacobian = 0.1;    // below this determinant anywhere, a pull is dropped (the field relaxed)
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(FieldParams, reachPx, reachFraction, edgePx, gridStepPx, minConfidence,
                                                minJacobian)

// One ROI's transform pulling one section's field.
struct FieldPull {
  std::string roi;
  cv::Rect2d box0;  // reference level-0 px
  Transform toRef;  // section level-0 -> reference level-0
  double confidence = 1;
};

class SectionField {
 public:
  SectionField() = default;  // the identity over an empty frame
  // `frame0`: the part of the reference frame the grid covers (the reference slide); outside it the
  // residual of the nearest node is used. Until the Jacobian determinant is at least
  // params.minJacobian at every corner of every cell, relaxes (each step said in notes()): widens the
  // edge width ρ, then drops the less confident of the two pulls nearest the fold.
  SectionField(const Transform& wholeToRef, std::vector<FieldPull> pulls, const cv::Rect2d& frame0,
               const FieldParams& params);

  // Reference level-0 point -> section level-0 point (the grid, bilinear).
  Eigen::Vector2d toSection(const Eigen::Vector2d& ref) const;
  // Section level-0 point -> reference level-0 point: the inverse of toSection by Newton steps from
  // the whole-tissue transform (to 1e-3 px); `converged` false where it did not get there.
  Eigen::Vector2d toReference(const Eigen::Vector2d& section, bool* converged = nullptr) const;
  // The residual d at a reference point, straight from the pulls (no grid): the field's definition.
  Eigen::Vector2d exactResidual(const Eigen::Vector2d& ref) const;

  const Transform& wholeToRef() const { return m_whole; }
  const std::vector<FieldPull>& pulls() const { return m_pulls; }  // those kept
  const cv::Rect2d& frame() const { return m_frame; }
  double step() const { return m_step; }
  double reach() const { return m_reach; }
  // CV_32FC2, node (i, j) at (nodesX()[i], nodesY()[j]): every `step` px plus the boxes' edges, so
  // that no cell straddles a box edge and the field over a box is exactly its (affine) residual.
  const cv::Mat& residual() const { return m_residual; }
  const std::vector<double>& nodesX() const { return m_xs; }
  const std::vector<double>& nodesY() const { return m_ys; }
  double minJacobian() const { return m_minJacobian; }  // over every cell corner of the grid
  const std::vector<std::string>& notes() const { return m_notes; }

 private:
  void sample();
  // The smallest determinant over the cells' corners and where (reference level-0).
  double jacobianCheck(Eigen::Vector2d* where) const;
  Eigen::Vector2d gridResidual(const Eigen::Vector2d& ref) const;

  Transform m_whole = Transform::Identity(), m_wholeInv = Transform::Identity();
  std::vector<FieldPull> m_pulls;
  std::vector<Transform> m_pullInv;  // A⁻¹ per pull
  cv::Rect2d m_frame;
  double m_step = 32, m_reach = 1, m_edge = 32;
  cv::Mat m_residual;
  std::vector<double> m_xs, m_ys;
  double m_minJacobian = 1;
  std::vector<std::string> m_notes;
};

// The merged field of slice `slice` of a registration (the reference's is the identity). `refSize0`
// is the reference slide's level-0 size (the grid's frame). Placements whose pair was not ok, below
// params.minConfidence or of a ROI in `leaveOut` do not pull.
SectionField mergedField(const StackTransforms& t, int slice, cv::Size refSize0, const FieldParams& params,
                         const std::vector<std::string>& leaveOut = {});

// The merged field of every slice of a registration (the reference's is the identity). `refSize0`
// is the reference slide's level-0 size (the grid's frame). Placements whose pair was not ok do not
// pull. Memory: 8 bytes per node, (w/step)·(h/step) nodes per slice.
std::vector<SectionField> mergedFields(const StackTransforms& t, cv::Size refSize0, const FieldParams& params,
                                       const std::vector<std::string>& leaveOut = {});

// The reference slide's level-0 size: transforms.json's, else read from the slide (IoError naming it).
cv::Size referenceSize(const StackTransforms& t);

}  // namespace wsi
