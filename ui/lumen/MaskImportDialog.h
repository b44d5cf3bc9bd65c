#pragma once
// File ▸ Import Lumen Masks…: lumen masks drawn elsewhere (PNG/TIFF, 0 outside, non-zero lumen),
// from a folder matched by a name pattern ({stem}_mask.png, {index2}.png, …) or by order, or from
// files chosen in section order; covering the whole slide at any resolution or the ROI box. The
// import runs on a worker with Cancel, the report (the CLI's) says which file each section got, and
// the masks become the session's for their ROIs (other ROIs keep theirs).
#include <QDialog>

class QButtonGroup;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QRadioButton;

namespace wsi::ui {

class MaskImportJob;
class Session;
struct MaskImportOutcome;

class MaskImportDialog : public QDialog {
  Q_OBJECT
 public:
  explicit MaskImportDialog(Session& session, QWidget* parent = nullptr);

  void setFolder(const QString& dir);       // and "from a folder"
  void setFiles(const QStringList& files);  // and "these files, in section order"
  void setPattern(const QString& pattern);  // "order" = the folder's images in natural order
  void setFrame(const QString& frame);      // "full-slide" | "roi"
  void setRoi(const QString& roi);          // empty: every ROI
  bool startImport();
  QString reportText() const;
  MaskImportJob* job() const { return m_job; }
  void reject() override;  // Cancel while running cancels the import

 Q_SIGNALS:
  void importFinished(bool ok);

 private:
  void buildForm();
  void browse();
  void onFinished(const std::shared_ptr<const MaskImportOutcome>& outcome);
  void updateEnabled();

  Session& m_session;
  MaskImportJob* m_job;
  QRadioButton* m_fromFolder = nullptr;
  QRadioButton* m_fromFiles = nullptr;
  QLineEdit* m_folder = nullptr;
  QStringList m_files;
  QLabel* m_filesLabel = nullptr;
  QComboBox* m_pattern = nullptr;
  QComboBox* m_frame = nullptr;
  QComboBox* m_roi = nullptr;
  QPlainTextEdit* m_report = nullptr;
  QPushButton* m_import = nullptr;
  QPushButton* m_close = nullptr;
};

}  // namespace wsi::ui
