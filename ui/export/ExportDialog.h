#pragma once
// File ▸ Export…: choose what (registered ROI stack, whole stack, transforms, elastix, lumen masks,
// Dice, QuPath GeoJSON), the format, the downsample, the ROI and the folder; the export runs in an ExportWorker
// with progress and Cancel. A folder that already has files is written into only after the user
// agreed; errors are shown in a message box (the message names the file or folder).
#include <functional>
#include <memory>

#include <QDialog>

#include "core/export/Export.h"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace wsi::ui {

class ExportWorker;

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ExportDialog(std::shared_ptr<const ExportInput> input, QWidget* parent = nullptr);

  // The choices as ExportParams (force is set only after the user agreed to a non-empty folder).
  ExportParams params() const;
  QString folder() const;
  void setFolder(const QString& dir);
  // Selects a kind ("roi-stack", …), a format ("tiff" | "ome-tiff"), a downsample, an ROI name.
  void choose(const QString& kind, const QString& format = {}, double downsample = 0, const QString& roi = {});
  // Starts the export (what the Export button does); false when it did not start.
  bool startExport();
  ExportWorker* worker() const { return m_worker; }
  // The message of the last run ("Exported 1 file …", "Cancelled …", the error).
  QString statusText() const;
  // Cancel while running cancels the export (its files are removed); otherwise closes.
  void reject() override;

  // Hooks for tests; by default message boxes.
  void setConfirmOverwrite(std::function<bool(const QString& folder)> ask) { m_confirm = std::move(ask); }
  void setShowError(std::function<void(const QString& message)> show) { m_showError = std::move(show); }

 Q_SIGNALS:
  void exportFinished(const QStringList& files);

 private:
  void buildForm();
  void updateEnabled();
  void browse();
  void onFinished(const QStringList& files, const QStringList& warnings, double seconds);
  void onFailed(const QString& message);
  void onCancelled();
  void setRunning(bool running);

  std::shared_ptr<const ExportInput> m_input;
  ExportWorker* m_worker;
  QComboBox* m_kind = nullptr;
  QComboBox* m_format = nullptr;
  QComboBox* m_roi = nullptr;
  QComboBox* m_field = nullptr;  // whole stack: merged field or whole-tissue transform
  QDoubleSpinBox* m_downsample = nullptr;
  QDoubleSpinBox* m_thickness = nullptr;
  QLineEdit* m_folder = nullptr;
  QPushButton* m_browse = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  QDialogButtonBox* m_buttons = nullptr;
  QPushButton* m_exportButton = nullptr;
  bool m_force = false;
  std::function<bool(const QString&)> m_confirm;
  std::function<void(const QString&)> m_showError;
};

}  // namespace wsi::ui
