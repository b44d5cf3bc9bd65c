#include "ui/vessel3d/VesselAnalysisPanel.h"

#include <QChart>
#include <QChartView>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/common/Error.h"
#include "core/common/Json.h"
#include "core/mesh/VesselCentreline.h"
#include "core/vessel/VesselAnalysisIo.h"
#include "ui/common/CoreJob.h"
#include "ui/roi/RoiModel.h"
#include "ui/vessel3d/DiameterChart.h"
#include "ui/vessel3d/ExportPaths.h"
#include "ui/vessel3d/VesselFiguresTable.h"

namespace wsi::ui {

VesselAnalysisPanel::VesselAnalysisPanel(QWidget* parent)
    : QWidget(parent), m_chart(new QChart), m_job(new CoreJob(QStringLiteral("vessel"), this)) {
  m_job->setCancelWins(true);  // a result finished after Cancel is dropped
  connect(m_job, &CoreJob::progress, this, &VesselAnalysisPanel::onProgress);
  connect(m_job, &CoreJob::failed, this,
          [this](const QString& message) { finish(tr("The vessels could not be analysed: %1").arg(message)); });
  connect(m_job, &CoreJob::cancelled, this, [this] { finish(tr("Vessel analysis cancelled.")); });
  m_table = new QTableWidget;
  m_table->verticalHeader()->hide();
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_chart->setMargins(QMargins(2, 2, 2, 2));
  m_chart->legend()->setAlignment(Qt::AlignRight);  // beside the plot: the height is for the curves
  m_chartView = new QChartView(m_chart);
  m_chartView->setRenderHint(QPainter::Antialiasing);
  m_chartView->setMinimumHeight(180);
  m_tabs = new QTabWidget;
  m_tabs->addTab(m_chartView, tr("Diameter"));
  m_tabs->addTab(m_table, tr("Figures"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(createButtons());
  layout->addWidget(m_tabs, 1);
  updateState();
}

VesselAnalysisPanel::~VesselAnalysisPanel() = default;  // m_job cancels and waits

QWidget* VesselAnalysisPanel::createButtons() {
  auto* w = new QWidget;
  auto* l = new QHBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  m_analyse = new QPushButton(tr("Analyse"));
  m_analyse->setToolTip(tr("Centre line, diameter, length, tortuosity and branch points of every ROI's lumen"));
  connect(m_analyse, &QPushButton::clicked, this, &VesselAnalysisPanel::analyse);
  m_cancel = new QPushButton(tr("Cancel"));
  m_cancel->setToolTip(tr("Stop the vessel analysis"));
  connect(m_cancel, &QPushButton::clicked, this, &VesselAnalysisPanel::cancel);
  m_export = new QPushButton(tr("Export analysis…"));
  m_export->setToolTip(tr("Write the figures (JSON, CSV) or the centre lines (VTP)"));
  connect(m_export, &QPushButton::clicked, this, &VesselAnalysisPanel::exportDialog);
  m_progress = new QProgressBar;
  m_progress->setMaximumWidth(140);
  m_status = new QLabel;
  m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  l->addWidget(m_analyse);
  l->addWidget(m_cancel);
  l->addWidget(m_export);
  l->addWidget(m_progress);
  l->addWidget(m_status, 1);
  return w;
}

void VesselAnalysisPanel::setInputs(std::vector<RegisteredMasks> masks, double sectionThicknessUm, Colours colours) {
  m_masks = std::move(masks);
  m_thicknessUm = sectionThicknessUm;
  m_colours = std::move(colours);
  checkOutOfDate();
  updateState();
}

bool VesselAnalysisPanel::isRunning() const { return m_job->isRunning(); }

void VesselAnalysisPanel::analyse() {
  if (isRunning() || m_masks.empty()) return;
  std::vector<RegisteredMasks> copies = m_masks;  // deep: the GUI may edit its masks meanwhile
  for (RegisteredMasks& m : copies)
    for (cv::Mat& s : m.sections) s = s.clone();
  VesselAnalysisParams params;
  params.sectionThicknessUm = m_thicknessUm;
  const std::vector<const void*> identity = maskIdentity(m_masks);
  m_job->start([copies = std::move(copies), params](Progress& p) { return analyseVessels(copies, params, p); },
               [this, identity](const std::shared_ptr<const VesselAnalysisResults>& r) {
                 auto shown = std::make_shared<VesselAnalysisResults>(*r);
                 shown->maskData = identity;  // of the GUI's masks, not of the copies analysed
                 onAnalysed(shown);
               });
  m_progress->setRange(0, 0);
  m_status->setText(tr("Analysing the vessels…"));
  updateState();
}

void VesselAnalysisPanel::cancel() {
  if (!isRunning()) return;
  m_job->cancel();
  m_cancel->setEnabled(false);
  m_status->setText(tr("Cancelling the vessel analysis…"));
}

QString VesselAnalysisPanel::figuresText() const { return m_figuresText; }
QString VesselAnalysisPanel::statusText() const { return m_status->text(); }

void VesselAnalysisPanel::onProgress(ProgressStage stage, int done, int total, const QString& detail) {
  if (stage == ProgressStage::Analysis) {
    m_progress->setRange(0, std::max(1, total));
    m_progress->setValue(done);
    if (!detail.isEmpty()) m_status->setText(tr("Analysing %1…").arg(detail));
  }
}

void VesselAnalysisPanel::onAnalysed(const std::shared_ptr<const VesselAnalysisResults>& result) {
  if (!result->error.empty()) {
    finish(tr("The vessels could not be analysed: %1").arg(QString::fromStdString(result->error)));
    return;
  }
  if (result->cancelled) {
    finish(tr("Vessel analysis cancelled."));
    return;
  }
  m_results = result;
  m_outOfDate = false;
  checkOutOfDate();  // the masks may have changed while it ran
  showResults();
  finish(tr("Analysed %n ROI(s).", nullptr, static_cast<int>(result->rois.size())));
}

void VesselAnalysisPanel::finish(const QString& status) {
  m_status->setText(status);
  updateState();
  Q_EMIT analysisFinished();
}

QColor VesselAnalysisPanel::colourFor(const std::string& roi, size_t index) const {
  for (const auto& [name, colour] : m_colours)
    if (name == roi && colour.isValid()) return colour;
  return RoiModel::paletteColour(index);
}

std::vector<CentrelineShape> VesselAnalysisPanel::shapes() const {
  std::vector<CentrelineShape> out;
  if (!m_results || m_outOfDate) return out;
  for (size_t i = 0; i < m_results->rois.size(); ++i) {
    const VesselAnalysis& a = m_results->rois[i];
    CentrelineShape s{colourFor(a.roiName, i), m_results->centrelines[i], {}};
    for (const Eigen::Vector3d& b : a.branchPoints) s.branchPoints.push_back({b.x(), b.y(), b.z()});
    out.push_back(std::move(s));
  }
  return out;
}

void VesselAnalysisPanel::showResults() {
  QStringList lines;
  std::vector<DiameterSeries> series;
  fillFiguresTable(*m_table, m_results->rois);
  bool micrometres = true;
  for (size_t i = 0; i < m_results->rois.size(); ++i) {
    const VesselAnalysis& a = m_results->rois[i];
    lines << vesselFiguresLine(a);
    if (a.status != StageStatus::Ok) continue;
    micrometres = micrometres && a.units.micrometres;
    series.push_back({QString::fromStdString(a.roiName), colourFor(a.roiName, i), trunkDiameterProfile(a)});
  }
  if (m_outOfDate) {
    const QString note = tr("Out of date: the masks or the section thickness changed since; analyse again.");
    lines.prepend(note);
    m_status->setText(note);
  }
  m_figuresText = lines.join(QLatin1Char('\n'));
  fillDiameterChart(*m_chart, series, micrometres);
  Q_EMIT centrelinesChanged(shapes());
}

void VesselAnalysisPanel::checkOutOfDate() {
  if (!m_results || m_outOfDate) return;
  if (m_results->maskData == maskIdentity(m_masks) && m_results->params.sectionThicknessUm == m_thicknessUm) return;
  m_outOfDate = true;
  showResults();  // the figures say so; the centre lines leave the view
}

void VesselAnalysisPanel::updateState() {
  const bool running = isRunning();
  m_analyse->setEnabled(!running && !m_masks.empty());
  m_analyse->setText(m_results ? tr("Analyse again") : tr("Analyse"));
  m_cancel->setVisible(running);
  m_cancel->setEnabled(running);
  m_progress->setVisible(running);
  m_export->setEnabled(!running && m_results != nullptr);
  m_tabs->setVisible(m_results != nullptr);
  const QString needsMasks = tr("Vessel analysis: needs lumen masks.");
  if (!running && !m_results && m_masks.empty()) m_status->setText(needsMasks);
  else if (m_status->text() == needsMasks) m_status->clear();
}

QStringList VesselAnalysisPanel::exportAnalysis(const QString& path) const {
  QStringList written;
  if (!m_results) return written;
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == QLatin1String("json")) {
    for (const std::string& f : writeVesselAnalyses(path.toStdString(), m_results->rois, m_results->params))
      written << QString::fromStdString(f);
  } else if (ext == QLatin1String("csv")) {
    const QString line = besidePath(path, QStringLiteral("-centreline.csv"));
    writeTextFilesTogether({{path.toStdString(), vesselFiguresCsv(m_results->rois)},
                            {line.toStdString(), centrelineCsv(m_results->rois)}});
    written << path << line;
  } else if (ext == QLatin1String("vtp")) {
    std::vector<const VesselAnalysis*> ok;
    for (const VesselAnalysis& a : m_results->rois)
      if (a.status == StageStatus::Ok) ok.push_back(&a);
    for (const VesselAnalysis* a : ok) {
      const QString file = ok.size() == 1 ? path : perRoiPath(path, a->roiName);
      writeCentrelineVtp(*a, file.toStdString());
      written << file;
    }
  } else {
    throw UsageError(path.toStdString(), "the analysis is written as .json, .csv or .vtp");
  }
  return written;
}

void VesselAnalysisPanel::exportDialog() {
  QString filter;
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export vessel analysis"), QString(),
      tr("Figures and centre lines, JSON + CSV (*.json);;Figures, CSV (*.csv);;Centre lines, VTK XML polydata (*.vtp)"),
      &filter);
  if (path.isEmpty()) return;
  path = withFilterSuffix(path, filter);
  try {
    const QStringList files = exportAnalysis(path);
    m_status->setText(
        tr("Exported %n file(s): %1", nullptr, static_cast<int>(files.size())).arg(files.join(QStringLiteral(", "))));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export vessel analysis"),
                         tr("The analysis could not be written: %1").arg(userMessage(e)));
  }
}

}  // namespace wsi::ui
