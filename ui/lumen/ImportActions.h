#pragma once
// File ▸ Import Lumen Masks… (the mask import dialog, with a result) and File ▸ Import QuPath
// Annotations… (GeoJSON: ROI boxes from the reference slide, lumen outlines for the result), placed
// before Export… in the File menu. Created by one line in app/gui/main.cpp; owned by the window.
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>

class QAction;

namespace wsi::ui {

class GeoJsonImportJob;
class MainWindow;
class MaskImportDialog;
struct GeoImportOutcome;

class ImportActions : public QObject {
  Q_OBJECT
 public:
  explicit ImportActions(MainWindow& window);

  QAction* maskImportAction() const { return m_masks; }
  QAction* geoJsonImportAction() const { return m_geoJson; }
  // Opens the mask import dialog (non-modal); returns it (tests fill it in).
  MaskImportDialog* openMaskImport();
  // Imports these GeoJSON files into the session (on a worker); false when it did not start.
  bool importGeoJson(const QStringList& files);
  GeoJsonImportJob* geoJsonJob() const { return m_job; }
  const QString& lastReport() const { return m_lastReport; }
  // How the GeoJSON report is shown (default: a message box).
  void setShowReport(std::function<void(const QString&)> show) { m_showReport = std::move(show); }

 private:
  void updateEnabled();
  void askGeoJson();
  void onGeoJson(const std::shared_ptr<const GeoImportOutcome>& outcome);

  MainWindow& m_window;
  QAction* m_masks;
  QAction* m_geoJson;
  GeoJsonImportJob* m_job;
  QString m_lastReport;
  std::function<void(const QString&)> m_showReport;
};

}  // namespace wsi::ui
