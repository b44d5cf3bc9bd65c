#pragma once
// Builds ground_truth.json section by section, so the generator renders each section once.
#include <vector>

#include "core/synth/SectionModel.h"
#include "core/synth/StackGenerator.h"

namespace wsi::synth {

std::string sectionName(int index);  // "section-01" for 0

class GroundTruthBuilder {
 public:
  explicit GroundTruthBuilder(const TissueBlock& block);
  // Sections must come in order 0, 1, …; section 0 fixes the ROI boxes.
  void addSection(const SectionModel& model, std::vector<SynthVesselMask>& masks);
  Json finish() const;

 private:
  const TissueBlock& m_block;
  Json m_sections = Json::array();
  std::vector<cv::Rect> m_rois;
  std::vector<cv::Point2d> m_roiBlock;
  std::vector<std::vector<cv::Point2d>> m_landmarksBlock;  // per tube: tissue points around its ROI centre
};

}  // namespace wsi::synth
