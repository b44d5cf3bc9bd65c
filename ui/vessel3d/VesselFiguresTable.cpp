#include "ui/vessel3d/VesselFiguresTable.h"

#include <QHeaderView>
#include <QLocale>
#include <QTableWidget>
#include <cmath>

#include "ui/vessel3d/MeshSummary.h"
#include "ui/vessel3d/VesselAnalysisPanel.h"

namespace wsi::ui {

namespace {

QString tortuosityText(double t) { return QLocale().toString(t, 'f', 3); }

QString surfaceText(const VesselAnalysis& a) {
  if (!std::isfinite(a.surface)) return QStringLiteral("–");
  const QString v = QLocale().toString(a.surface, 'f', 0);
  return a.units.micrometres ? VesselAnalysisPanel::tr("%1 µm²").arg(v) : VesselAnalysisPanel::tr("%1 px²").arg(v);
}

QStringList rowTexts(const VesselAnalysis& a) {
  const bool um = a.units.micrometres;
  return {QString::fromStdString(a.roiName),
          lengthText(a.length, um),
          lengthText(a.trunkLength, um),
          tortuosityText(a.tortuosity),
          lengthText(2 * a.meanRadius, um),
          lengthText(2 * a.minRadius, um),
          volumeText(a.volume, um),
          surfaceText(a),
          QLocale().toString(static_cast<int>(a.branchPoints.size()))};
}

}  // namespace

QString vesselFiguresLine(const VesselAnalysis& a) {
  const QString roi = QString::fromStdString(a.roiName);
  if (a.status != StageStatus::Ok)
    return VesselAnalysisPanel::tr("%1: not analysed: %2").arg(roi, QString::fromStdString(a.message));
  const QStringList t = rowTexts(a);
  QString line =
      VesselAnalysisPanel::tr("%1: length %2 (trunk %3), tortuosity %4, diameter %5 (smallest %6), volume %7")
          .arg(t[kColRoi], t[kColLength], t[kColTrunk], t[kColTortuosity], t[kColDiameter], t[kColSmallest],
               t[kColVolume]);
  if (std::isfinite(a.surface)) line += VesselAnalysisPanel::tr(", surface %1").arg(t[kColSurface]);
  line += VesselAnalysisPanel::tr(", %n branch point(s)", nullptr, static_cast<int>(a.branchPoints.size()));
  if (!a.units.micrometres) line += QLatin1Char(' ') + VesselAnalysisPanel::tr("(µm/px unknown: level-0 px)");
  return line;
}

void fillFiguresTable(QTableWidget& table, const std::vector<VesselAnalysis>& rois) {
  table.clear();
  table.setColumnCount(kFiguresColumns);
  table.setHorizontalHeaderLabels({VesselAnalysisPanel::tr("ROI"), VesselAnalysisPanel::tr("Length"),
                                   VesselAnalysisPanel::tr("Trunk"), VesselAnalysisPanel::tr("Tortuosity"),
                                   VesselAnalysisPanel::tr("Diameter"), VesselAnalysisPanel::tr("Smallest"),
                                   VesselAnalysisPanel::tr("Volume"), VesselAnalysisPanel::tr("Surface"),
                                   VesselAnalysisPanel::tr("Branch points")});
  table.setRowCount(static_cast<int>(rois.size()));
  for (int r = 0; r < static_cast<int>(rois.size()); ++r) {
    const VesselAnalysis& a = rois[static_cast<size_t>(r)];
    const QString tip = vesselFiguresLine(a);
    QStringList cells = rowTexts(a);
    if (a.status != StageStatus::Ok) {  // the reason across the row
      cells = QStringList(kFiguresColumns, QString());
      cells[kColRoi] = QString::fromStdString(a.roiName);
      cells[kColLength] = VesselAnalysisPanel::tr("not analysed: %1").arg(QString::fromStdString(a.message));
    }
    for (int c = 0; c < kFiguresColumns; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setToolTip(tip);
      item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
      if (c != kColRoi) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table.setItem(r, c, item);
    }
  }
  table.resizeColumnsToContents();
}

}  // namespace wsi::ui
