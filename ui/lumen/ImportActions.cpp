#include "ui/lumen/ImportActions.h"

#include <QAction>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <algorithm>

#include "ui/lumen/GeoJsonImport.h"
#include "ui/lumen/MaskImportDialog.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/roi/RoiModel.h"
#include "ui/session/Session.h"

namespace wsi::ui {

ImportActions::ImportActions(MainWindow& window)
    : QObject(&window), m_window(window), m_masks(new QAction(tr("Import &Lumen Masks…"), this)),
      m_geoJson(new QAction(tr("Import &QuPath Annotations (GeoJSON)…"), this)), m_job(new GeoJsonImportJob(this)) {
  m_masks->setObjectName(QStringLiteral("importMasksAction"));
  m_masks->setStatusTip(tr("Lumen masks drawn elsewhere, one image per section, for the registered ROIs"));
  m_geoJson->setObjectName(QStringLiteral("importGeoJsonAction"));
  m_geoJson->setStatusTip(tr("Rectangles of the reference slide become ROIs; polygons become lumen masks"));
  if (QMenu* file = window.actions() ? window.actions()->fileMenu : nullptr) {
    QAction* before = window.actions()->quit;
    for (QAction* a : file->actions())
      if (a->objectName() == QLatin1String("exportAction")) before = a;
    file->insertAction(before, m_masks);
    file->insertAction(before, m_geoJson);
    file->insertSeparator(before);
  }
  m_showReport = [this](const QString& text) {
    QMessageBox::information(&m_window, tr("Import QuPath Annotations"), text);
  };
  Session* session = window.session();
  connect(session, &Session::resultChanged, this, &ImportActions::updateEnabled);
  connect(session, &Session::stackChanged, this, &ImportActions::updateEnabled);
  connect(m_masks, &QAction::triggered, this, [this] { openMaskImport(); });
  connect(m_geoJson, &QAction::triggered, this, &ImportActions::askGeoJson);
  connect(m_job, &GeoJsonImportJob::finished, this, &ImportActions::onGeoJson);
  updateEnabled();
}

void ImportActions::updateEnabled() {
  m_masks->setEnabled(m_window.registration() != nullptr);
  m_geoJson->setEnabled(m_window.stack() != nullptr && !m_job->isRunning());
}

MaskImportDialog* ImportActions::openMaskImport() {
  if (!m_window.registration()) return nullptr;
  auto* dialog = new MaskImportDialog(*m_window.session(), &m_window);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
  return dialog;
}

void ImportActions::askGeoJson() {
  const QStringList files = QFileDialog::getOpenFileNames(&m_window, tr("QuPath annotations, one file per slide"),
                                                          QString(), tr("GeoJSON (*.geojson *.json);;All files (*)"));
  if (!files.isEmpty()) importGeoJson(files);
}

bool ImportActions::importGeoJson(const QStringList& files) {
  Session& s = *m_window.session();
  if (!s.stack() || files.isEmpty() || m_job->isRunning()) return false;
  GeoImportRequest request;
  request.registration = s.result();
  request.files = files;
  for (size_t i : s.stack()->activeIndices()) request.slides.push_back(s.stack()->slice(i).path());
  const int ref = request.registration ? -1 : s.referenceSlice();
  request.referenceSlide = request.registration
                               ? request.registration->files.at(size_t(request.registration->reference))
                               : (ref >= 0 ? s.stack()->slice(size_t(ref)).path() : std::string());
  if (!m_job->start(std::move(request))) return false;
  m_window.statusBar()->showMessage(tr("Importing %n GeoJSON file(s)…", nullptr, int(files.size())));
  updateEnabled();
  return true;
}

void ImportActions::onGeoJson(const std::shared_ptr<const GeoImportOutcome>& o) {
  updateEnabled();
  Session& s = *m_window.session();
  QString text = o->report;
  if (!o->error.isEmpty()) text = tr("Nothing was imported: %1").arg(o->error);
  else if (o->cancelled) text = tr("The import was cancelled; nothing changed.");
  else {
    RoiModel& rois = *s.roiModel();
    for (const RoiSpec& r : o->rois) {  // an ROI of the same name takes the new box
      const QString name = QString::fromStdString(r.name);
      const QRect box(r.box0.x, r.box0.y, r.box0.width, r.box0.height);
      int index = -1;
      for (int i = 0; i < rois.count(); ++i)
        if (rois.item(i).name == name) index = i;
      if (index >= 0) rois.setBox(index, box);
      else rois.addRoi(box, name);
    }
    if (!o->lumen.empty()) {
      std::vector<LumenEntry> lumen = o->lumen;
      for (const LumenEntry& old : s.lumen())
        if (std::none_of(lumen.begin(), lumen.end(),
                         [&](const LumenEntry& e) { return e.masks.roiName == old.masks.roiName; }))
          lumen.push_back(old);
      if (!s.setLumen(std::move(lumen), o->registration))
        text += QLatin1Char('\n') + tr("The result changed meanwhile: the outlines were not used.");
    }
  }
  m_lastReport = text;
  m_window.statusBar()->showMessage(tr("QuPath annotations imported"), 5000);
  if (m_showReport) m_showReport(text);
}

}  // namespace wsi::ui
