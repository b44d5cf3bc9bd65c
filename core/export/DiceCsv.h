#pragma once
// The Dice report of registered lumen masks: one row per consecutive pair of sections per ROI.
#include <string>
#include <vector>

#include "core/lumen/RegisteredMasks.h"

namespace wsi {

// "roi,section_a,section_b,dice\n" then one row per pair (sections 1-based); the Dice field is
// empty when a mask is missing or both are empty (undefined). A last row per ROI gives the mean.
std::string diceCsv(const std::vector<const RegisteredMasks*>& masks);

}  // namespace wsi
