#pragma once
// Files of `wsistack-cli analyse` (and the 3D dock's export): FILE.json with every ROI's figures,
// branches and centre line; FILE.csv with one line of figures per ROI; FILE-centreline.csv with the
// centre line (the diameter profile). Keys carry the unit: length_um, volume_um3 … or, when µm/px
// is unknown, length_px, volume_px3 … with z in sections (section 1 at 0), and the notes say so.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/vessel/VesselMorphometry.h"
#include "core/vessel/VesselParams.h"

namespace wsi {

// One ROI: roi, status, message, units, z_unit, mpp, section_thickness_um, length_*, trunk_length_*,
// chord_*, tortuosity, volume_*, surface_* (null until measured), mean/min/max_radius_*,
// branch_points [[x,y,z]…], branches [{id, parent, start, end, length_*, mean_radius_*, first, count}…],
// trunk [ids], centreline [[x,y,z,radius]…], sections {first, last} (1-based), openings, blind_ends,
// pruned_branches, lumen_pieces, voxels, notes.
Json vesselAnalysisToJson(const VesselAnalysis& a);
// {"format": "wsistack-vessel-analysis", "format_version": 1, "params": …, "rois": […]}
Json vesselAnalysesToJson(const std::vector<VesselAnalysis>& rois, const VesselAnalysisParams& params);
// roi,status,units,length,trunk_length,chord,tortuosity,volume,surface,mean_radius,min_radius,max_radius,
// branch_points,branches,first_section,last_section
std::string vesselFiguresCsv(const std::vector<VesselAnalysis>& rois);
// roi,units,branch,point,x,y,z,radius,diameter,distance (along the branch from its start)
std::string centrelineCsv(const std::vector<VesselAnalysis>& rois);

// FILE.json, FILE.csv and FILE-centreline.csv (FILE = `jsonPath` without ".json") written together
// (atomically); IoError naming the file. Returns the three paths.
std::vector<std::string> writeVesselAnalyses(const std::string& jsonPath, const std::vector<VesselAnalysis>& rois,
                                             const VesselAnalysisParams& params, const Json& extra = Json::object());

// A figure as the GUI and the CSV print it: fixed notation, no exponent, `digits` significant
// digits at most (e.g. 1234.5, 0.0123, 3.25e6 -> "3250000").
std::string readableNumber(double v, int digits = 4);

}  // namespace wsi
