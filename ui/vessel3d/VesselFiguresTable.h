#pragma once
// The vessel analysis's figures for a person: one table row per ROI (length, trunk, tortuosity,
// mean and smallest diameter, volume, surface, branch points, each with its unit, no e-notation)
// and the same as one line of text (the row's tooltip, copied with the table).
#include <QString>
#include <vector>

#include "core/vessel/VesselMorphometry.h"

class QTableWidget;

namespace wsi::ui {

enum FiguresColumn {
  kColRoi,
  kColLength,
  kColTrunk,
  kColTortuosity,
  kColDiameter,
  kColSmallest,
  kColVolume,
  kColSurface,
  kColBranchPoints,
  kFiguresColumns
};

void fillFiguresTable(QTableWidget& table, const std::vector<VesselAnalysis>& rois);

// "v1: length 412.3 µm (trunk 400.1 µm), tortuosity 1.052, diameter 38.2 µm (smallest 31.0 µm),
// volume 0.412 mm³, surface 31,000 µm², 1 branch point" (or why it was not analysed).
QString vesselFiguresLine(const VesselAnalysis& a);

}  // namespace wsi::ui
