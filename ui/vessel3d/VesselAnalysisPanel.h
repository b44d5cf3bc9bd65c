#pragma once
// The 3D dock's vessel analysis: "Analyse" runs core/vessel's morphometry of every ROI's lumen
// masks on a worker (progress, Cancel), then shows the figures (length, tortuosity, mean and
// smallest diameter, volume, surface, branch points; a table on the "Figures" tab) in µm where the slides' µm/px is
// known (else level-0 px, said so), the diameter along each vessel as a chart ("Diameter" tab), and hands the centre
// lines to the 3D view (centrelinesChanged). "Export analysis…" writes JSON + CSV, the figures as CSV or the centre
// lines as VTP. New masks or another section thickness make the shown analysis out of date: its centre lines leave the
// view and the figures say so.
#include <QColor>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/lumen/RegisteredMasks.h"
#include "ui/vessel3d/VesselAnalysisJob.h"
#include "ui/vessel3d/VesselScene.h"

class QChart;
class QChartView;
class QLabel;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTableWidget;

namespace wsi::ui {

class CoreJob;

class VesselAnalysisPanel : public QWidget {
  Q_OBJECT
 public:
  explicit VesselAnalysisPanel(QWidget* parent = nullptr);
  ~VesselAnalysisPanel() override;  // cancels a running analysis and waits for it

  using Colours = std::vector<std::pair<std::string, QColor>>;
  void setInputs(std::vector<RegisteredMasks> masks, double sectionThicknessUm, Colours colours);

  void analyse();
  void cancel();
  bool isRunning() const;
  bool isOutOfDate() const { return m_outOfDate; }
  // The analysis shown (null before the first one finished).
  std::shared_ptr<const VesselAnalysisResults> results() const { return m_results; }
  // By the extension: .json (with .csv and -centreline.csv beside it), .csv (figures, and
  // -centreline.csv beside it), .vtp (centre lines; name_<roi>.vtp for several ROIs). Returns the
  // files written; IoError/UsageError from core.
  QStringList exportAnalysis(const QString& path) const;
  QString figuresText() const;  // one line per ROI (vesselFiguresLine), "Out of date…" first when it is
  QTableWidget* figuresTable() const { return m_table; }
  QString statusText() const;
  QPushButton* analyseButton() const { return m_analyse; }
  QPushButton* cancelButton() const { return m_cancel; }
  QPushButton* exportButton() const { return m_export; }
  QChart* chart() const { return m_chart; }

 Q_SIGNALS:
  void centrelinesChanged(const std::vector<CentrelineShape>& lines);
  void analysisFinished();  // after every run, also an error or a cancel

 private:
  QWidget* createButtons();
  void onProgress(ProgressStage stage, int done, int total, const QString& detail);
  void onAnalysed(const std::shared_ptr<const VesselAnalysisResults>& result);
  void finish(const QString& status);
  void showResults();
  void checkOutOfDate();
  void exportDialog();
  void updateState();
  QColor colourFor(const std::string& roi, size_t index) const;
  std::vector<CentrelineShape> shapes() const;

  QPushButton* m_analyse = nullptr;
  QPushButton* m_cancel = nullptr;
  QPushButton* m_export = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  QTabWidget* m_tabs = nullptr;  // "Diameter" (the chart) and "Figures" (the table)
  QTableWidget* m_table = nullptr;
  QString m_figuresText;  // the figures as lines of text (figuresText)
  QChart* m_chart = nullptr;
  QChartView* m_chartView = nullptr;
  CoreJob* m_job = nullptr;

  std::vector<RegisteredMasks> m_masks;
  double m_thicknessUm = 4;
  Colours m_colours;
  std::shared_ptr<const VesselAnalysisResults> m_results;
  bool m_outOfDate = false;
};

}  // namespace wsi::ui
