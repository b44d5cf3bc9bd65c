#pragma once
// The synthetic generator's ground truth (OUT/ground_truth.json, written by core/synth) as read
// by the evaluator.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Transform.h"

namespace wsi {

struct TruthVesselSection {
  std::string id;
  std::string maskPath;        // absolute
  cv::Point maskOffset;        // level-0 px of the mask's top-left in the section
  cv::Point2d roiCenter;       // where the reference ROI centre's tissue lies in this section
  double contentFraction = 0;  // share of the lumen holding plasma and red cells (0 in older ground truth)
  // Where the tissue landmarks around the reference ROI lie in this section, in the same order in
  // every section; NaN where a landmark falls into a gap or fold here (none in older ground truth).
  std::vector<cv::Point2d> landmarks;
};

struct TruthSection {
  std::string file;  // absolute path of the slide
  Transform blockToSection = Transform::Identity();
  double zUm = 0;  // depth of the section in the block (µm)
  std::vector<TruthVesselSection> vessels;
  const TruthVesselSection* vessel(const std::string& id) const;
};

struct TruthVessel {
  std::string id;
  cv::Rect roi;  // suggested ROI, level-0 px of section 1
};

struct GroundTruth {
  std::string dir;
  double mpp = 0;
  std::vector<TruthVessel> vessels;
  std::vector<TruthSection> sections;
  // True rigid transform of section i into the frame of section `ref`: B_ref · B_i⁻¹.
  Transform trueToRef(int i, int ref) const;
};

// Reads DIR/ground_truth.json; IoError naming the file on a missing or malformed file.
GroundTruth readGroundTruth(const std::string& dir);

}  // namespace wsi
