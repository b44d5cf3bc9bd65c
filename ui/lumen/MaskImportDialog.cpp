#include "ui/lumen/MaskImportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/common/EnumCombo.h"
#include "ui/lumen/MaskImportJob.h"
#include "ui/session/Session.h"

namespace wsi::ui {

MaskImportDialog::MaskImportDialog(Session& session, QWidget* parent)
    : QDialog(parent), m_session(session), m_job(new MaskImportJob(this)) {
  setWindowTitle(tr("Import Lumen Masks"));
  buildForm();
  connect(m_job, &MaskImportJob::finished, this, &MaskImportDialog::onFinished);
  updateEnabled();
  resize(640, 480);
}

void MaskImportDialog::buildForm() {
  m_fromFolder = new QRadioButton(tr("From a folder"), this);
  m_fromFiles = new QRadioButton(tr("These files, one per section in stack order"), this);
  m_fromFolder->setChecked(true);
  m_folder = new QLineEdit(this);
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(m_folder, 1);
  folderRow->addWidget(browse);
  m_filesLabel = new QLabel(tr("no files chosen"), this);
  m_pattern = new QComboBox(this);
  m_pattern->setEditable(true);
  m_pattern->addItems({QStringLiteral("{stem}_mask.png"), QStringLiteral("{stem}.png"),
                       QStringLiteral("{stem}_mask.tif"), QStringLiteral("{roi}/{stem}_mask.png"),
                       QStringLiteral("mask-{index2}.png"), QStringLiteral("order")});
  m_pattern->setToolTip(
      tr("{stem}: slide file name without extension, {index}: position in the stack (1-based), "
         "{index0}: 0-based, {index2}/{index3}: zero-padded, {roi}: ROI name; "
         "order: the folder's images in natural order, one per section"));
  m_frame = new QComboBox(this);
  m_frame->addItem(tr("Whole slide (any resolution; scaled to level 0)"), enumItemData(MaskFrame::FullSlide));
  m_frame->addItem(tr("The ROI box of the registered stack"), enumItemData(MaskFrame::Roi));
  m_roi = new QComboBox(this);
  if (const auto reg = m_session.result()) {
    if (reg->rois.size() > 1) m_roi->addItem(tr("Every ROI"), QString());
    for (const RoiSpec& r : reg->rois) m_roi->addItem(QString::fromStdString(r.name), QString::fromStdString(r.name));
  }
  auto* form = new QFormLayout;
  form->addRow(m_fromFolder);
  form->addRow(tr("Folder"), folderRow);
  form->addRow(tr("File names"), m_pattern);
  form->addRow(m_fromFiles);
  form->addRow(tr("Files"), m_filesLabel);
  form->addRow(tr("Masks cover"), m_frame);
  form->addRow(tr("ROI"), m_roi);
  m_report = new QPlainTextEdit(this);
  m_report->setReadOnly(true);
  m_report->setPlaceholderText(tr("The report of the import: which file each section got."));
  auto* buttons = new QDialogButtonBox(this);
  m_import = buttons->addButton(tr("Import"), QDialogButtonBox::AcceptRole);
  m_close = buttons->addButton(QDialogButtonBox::Close);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_report, 1);
  layout->addWidget(buttons);
  connect(browse, &QPushButton::clicked, this, &MaskImportDialog::browse);
  connect(m_import, &QPushButton::clicked, this, &MaskImportDialog::startImport);
  connect(m_close, &QPushButton::clicked, this, &MaskImportDialog::reject);
  connect(m_folder, &QLineEdit::textChanged, this, &MaskImportDialog::updateEnabled);
  connect(m_fromFolder, &QRadioButton::toggled, this, &MaskImportDialog::updateEnabled);
}

void MaskImportDialog::browse() {
  if (m_fromFolder->isChecked()) {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder of lumen masks"), m_folder->text());
    if (!dir.isEmpty()) setFolder(dir);
    return;
  }
  const QStringList files = QFileDialog::getOpenFileNames(this, tr("Lumen masks, in section order"), m_folder->text(),
                                                          tr("Images (*.png *.tif *.tiff);;All files (*)"));
  if (!files.isEmpty()) setFiles(files);
}

void MaskImportDialog::setFolder(const QString& dir) {
  m_folder->setText(dir);
  m_fromFolder->setChecked(true);
}

void MaskImportDialog::setFiles(const QStringList& files) {
  m_files = files;
  m_fromFiles->setChecked(true);
  m_filesLabel->setText(tr("%n file(s), the first %1", nullptr, int(files.size()))
                            .arg(files.isEmpty() ? QString() : QDir::toNativeSeparators(files.front())));
  updateEnabled();
}

void MaskImportDialog::setPattern(const QString& pattern) { m_pattern->setCurrentText(pattern); }
void MaskImportDialog::setFrame(const QString& frame) {
  m_frame->setCurrentIndex(std::max(0, m_frame->findData(frame)));
}
void MaskImportDialog::setRoi(const QString& roi) { m_roi->setCurrentIndex(std::max(0, m_roi->findData(roi))); }
QString MaskImportDialog::reportText() const { return m_report->toPlainText(); }

void MaskImportDialog::updateEnabled() {
  const bool running = m_job->isRunning();
  const bool ready = m_fromFolder->isChecked() ? !m_folder->text().trimmed().isEmpty() : !m_files.isEmpty();
  m_import->setEnabled(!running && ready && m_session.result());
  m_close->setText(running ? tr("Cancel") : tr("Close"));
  m_pattern->setEnabled(m_fromFolder->isChecked() && !running);
}

bool MaskImportDialog::startImport() {
  if (m_job->isRunning() || !m_session.result()) return false;
  MaskImportRequest request;
  request.registration = m_session.result();
  if (m_fromFolder->isChecked()) request.folder = m_folder->text().trimmed();
  else request.files = m_files;
  request.params.pattern = m_pattern->currentText().trimmed().toStdString();
  request.params.frame = enumValueOf<MaskFrame>(m_frame);
  request.roi = m_roi->currentData().toString();
  if (!m_job->start(std::move(request))) return false;
  m_session.setWorkRunning(Work::MaskImport, true, [this] { m_job->cancel(); });
  m_report->setPlainText(tr("Importing…"));
  updateEnabled();
  return true;
}

void MaskImportDialog::onFinished(const std::shared_ptr<const MaskImportOutcome>& outcome) {
  m_session.setWorkRunning(Work::MaskImport, false);
  updateEnabled();
  if (outcome->cancelled) {
    m_report->setPlainText(tr("Cancelled; the masks are as they were."));
    return Q_EMIT importFinished(false);
  }
  if (!outcome->error.isEmpty()) {
    m_report->setPlainText(tr("Nothing was imported: %1").arg(outcome->error));
    return Q_EMIT importFinished(false);
  }
  // The imported ROIs replace theirs; the others keep what they had.
  std::vector<LumenEntry> lumen = outcome->lumen;
  for (const LumenEntry& old : m_session.lumen()) {
    const bool replaced = std::any_of(lumen.begin(), lumen.end(),
                                      [&](const LumenEntry& e) { return e.masks.roiName == old.masks.roiName; });
    if (!replaced) lumen.push_back(old);
  }
  const bool ok = m_session.setLumen(std::move(lumen), outcome->registration);
  m_report->setPlainText(outcome->report + QLatin1Char('\n') +
                         (ok ? tr("Imported the masks of %n ROI(s); their Dice is in the Results tab.", nullptr,
                                  int(outcome->lumen.size()))
                             : tr("The result changed during the import: the masks were not used.")));
  Q_EMIT importFinished(ok);
}

void MaskImportDialog::reject() {
  if (m_job->isRunning()) {
    m_job->cancel();
    return;
  }
  QDialog::reject();
}

}  // namespace wsi::ui
