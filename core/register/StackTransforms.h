#pragma once
// The transforms of a registered stack: what transforms.json holds and what every later step
// (export, lumen, mesh, evaluation, projects) needs. A registration run (StackRegistration,
// core/register/StackRegistrar.h) is this plus its report; read and written in
// core/register/RegistrationIo.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Transform.h"

namespace wsi {

struct RoiSpec {
  std::string name;
  cv::Rect box0;  // level-0 px of the reference slice
};

struct StackTransforms {
  int reference = 0;
  std::vector<std::string> files;
  std::vector<RoiSpec> rois;
  std::vector<Transform> wholeToRef;                  // [slice] whole-tissue chain
  std::vector<std::vector<Transform>> regionalToRef;  // [roi][slice] after the regional stage
  // [roi][slice] after fine (= regional if off), and after the stack-level solution when it ran
  std::vector<std::vector<Transform>> finalToRef;
  // [roi][slice], as transforms.json says them: whether the pair's status was ok (the reference
  // slice counts as ok) and the ROI's confidence. Empty when not known (every placement then ok).
  std::vector<std::vector<bool>> roiOk;
  std::vector<std::vector<double>> roiConfidence;
  // Level-0 size per slice (0x0 where unknown: transforms.json before format 1.1, an unreadable slide).
  std::vector<cv::Size> sizes0;
};

}  // namespace wsi
