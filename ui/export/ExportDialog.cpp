#include "ui/export/ExportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/common/EnumCombo.h"
#include "ui/export/ExportWorker.h"

namespace wsi::ui {
namespace {

bool usesFormat(ExportKind k) {
  return k == ExportKind::RoiStack || k == ExportKind::WholeStack || k == ExportKind::Masks;
}
bool usesDownsample(ExportKind k) {
  return k == ExportKind::RoiStack || k == ExportKind::WholeStack || k == ExportKind::Elastix || k == ExportKind::Field;
}
bool perRoi(ExportKind k) {
  return k != ExportKind::WholeStack && k != ExportKind::Transforms && k != ExportKind::Field;
}

}  // namespace

ExportDialog::ExportDialog(std::shared_ptr<const ExportInput> input, QWidget* parent)
    : QDialog(parent), m_input(std::move(input)), m_worker(new ExportWorker(this)) {
  setWindowTitle(tr("Export", "window title"));
  m_confirm = [this](const QString& dir) {
    return QMessageBox::question(this, tr("Export", "window title"),
                                 tr("The folder %1 already has files. Write the export into it? Files with the "
                                    "same names are replaced.")
                                     .arg(QDir::toNativeSeparators(dir))) == QMessageBox::Yes;
  };
  m_showError = [this](const QString& message) { QMessageBox::critical(this, tr("Export failed"), message); };
  buildForm();
  connect(m_worker, &ExportWorker::progress, this, [this](ProgressStage, int done, int total, const QString& detail) {
    m_progress->setRange(0, std::max(1, total));
    m_progress->setValue(done);
    m_status->setText(tr("Exporting %1").arg(detail));
  });
  connect(m_worker, &ExportWorker::finished, this, &ExportDialog::onFinished);
  connect(m_worker, &ExportWorker::failed, this, &ExportDialog::onFailed);
  connect(m_worker, &ExportWorker::cancelled, this, &ExportDialog::onCancelled);
  updateEnabled();
}

void ExportDialog::buildForm() {
  m_kind = new QComboBox(this);
  m_kind->addItem(tr("Registered ROI stack"), enumItemData(ExportKind::RoiStack));
  m_kind->addItem(tr("Whole registered stack"), enumItemData(ExportKind::WholeStack));
  m_kind->addItem(tr("Transforms (transforms.json)"), enumItemData(ExportKind::Transforms));
  m_kind->addItem(tr("elastix/transformix TransformParameters"), enumItemData(ExportKind::Elastix));
  m_kind->addItem(tr("Registered lumen masks"), enumItemData(ExportKind::Masks));
  m_kind->addItem(tr("Dice report (CSV)"), enumItemData(ExportKind::Dice));
  m_kind->addItem(tr("QuPath annotations (GeoJSON per slide: ROI boxes, lumen outlines)"),
                  enumItemData(ExportKind::GeoJson));
  m_kind->addItem(tr("Merged field (displacement images, elastix DeformationFieldTransform)"),
                  enumItemData(ExportKind::Field));
  m_field = new QComboBox(this);
  m_field->addItem(tr("Merged field (every ROI, smooth in between)"), enumItemData(SectionMapping::Merged));
  m_field->addItem(tr("Whole-tissue transform"), enumItemData(SectionMapping::WholeTissue));
  m_field->setToolTip(
      tr("How the whole registered stack carries each section into the reference frame: one "
         "smooth field that equals each ROI's transform over its box, or the single "
         "whole-tissue transform"));
  m_format = new QComboBox(this);
  m_format->addItem(tr("TIFF stack (ImageJ/Fiji)"), enumItemData(StackFormat::ImageJTiff));
  m_format->addItem(tr("OME-TIFF"), enumItemData(StackFormat::OmeTiff));
  m_roi = new QComboBox(this);
  for (const auto& r : m_input->transforms.rois)
    m_roi->addItem(QString::fromStdString(r.name), QString::fromStdString(r.name));
  if (m_input->transforms.rois.size() > 1) m_roi->addItem(tr("All ROIs (elastix, masks, Dice, GeoJSON)"), QString());
  m_downsample = new QDoubleSpinBox(this);
  m_downsample->setRange(1, 4096);
  m_downsample->setDecimals(2);
  m_downsample->setToolTip(tr("Level-0 pixels per exported pixel (1 = full resolution)"));
  m_thickness = new QDoubleSpinBox(this);
  m_thickness->setRange(0.01, 1000);
  m_thickness->setValue(ExportParams{}.sectionThicknessUm);
  m_thickness->setSuffix(tr(" µm"));
  m_folder = new QLineEdit(this);
  m_browse = new QPushButton(tr("Browse…"), this);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(m_folder, 1);
  folderRow->addWidget(m_browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Export", "form label: what to export"), m_kind);
  form->addRow(tr("Format"), m_format);
  form->addRow(tr("ROI"), m_roi);
  form->addRow(tr("Sections mapped by"), m_field);
  form->addRow(tr("Downsample"), m_downsample);
  form->addRow(tr("Section thickness"), m_thickness);
  form->addRow(tr("Folder"), folderRow);
  m_progress = new QProgressBar(this);
  m_status = new QLabel(this);
  m_status->setWordWrap(true);
  m_buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  m_exportButton = m_buttons->addButton(tr("Export", "button: start the export"), QDialogButtonBox::AcceptRole);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_progress);
  layout->addWidget(m_status);
  layout->addWidget(m_buttons);
  connect(m_kind, &QComboBox::currentIndexChanged, this, &ExportDialog::updateEnabled);
  connect(m_folder, &QLineEdit::textChanged, this, &ExportDialog::updateEnabled);
  connect(m_browse, &QPushButton::clicked, this, &ExportDialog::browse);
  connect(m_exportButton, &QPushButton::clicked, this, &ExportDialog::startExport);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
}

void ExportDialog::updateEnabled() {
  const ExportKind kind = enumValueOf<ExportKind>(m_kind);
  const bool running = m_worker->isRunning();
  const bool masks = kind == ExportKind::Masks || kind == ExportKind::Dice;
  m_format->setEnabled(!running && usesFormat(kind));
  m_downsample->setEnabled(!running && usesDownsample(kind));
  m_thickness->setEnabled(!running && usesFormat(kind));
  m_roi->setEnabled(!running && perRoi(kind));
  m_field->setEnabled(!running && kind == ExportKind::WholeStack);
  m_kind->setEnabled(!running);
  m_folder->setEnabled(!running);
  m_browse->setEnabled(!running);
  const bool possible = !masks || !m_input->masks.empty();
  m_exportButton->setEnabled(!running && possible && !m_folder->text().trimmed().isEmpty());
  if (!possible && !running) m_status->setText(tr("No lumen masks yet: segment or import them first."));
}

ExportParams ExportDialog::params() const {
  ExportParams p;
  p.kind = enumValueOf<ExportKind>(m_kind);
  p.format = enumValueOf<StackFormat>(m_format);
  p.roi = perRoi(p.kind) ? m_roi->currentData().toString().toStdString() : std::string();
  p.downsample = m_downsample->value();
  p.field = enumValueOf<SectionMapping>(m_field);
  p.sectionThicknessUm = m_thickness->value();
  p.force = m_force;
  return p;
}

QString ExportDialog::folder() const { return m_folder->text().trimmed(); }
void ExportDialog::setFolder(const QString& dir) { m_folder->setText(dir); }

void ExportDialog::choose(const QString& kind, const QString& format, double downsample, const QString& roi) {
  if (const int i = m_kind->findData(kind); i >= 0) m_kind->setCurrentIndex(i);
  if (const int i = m_format->findData(format); i >= 0) m_format->setCurrentIndex(i);
  if (downsample > 0) m_downsample->setValue(downsample);
  if (const int i = m_roi->findData(roi); i >= 0) m_roi->setCurrentIndex(i);
}

QString ExportDialog::statusText() const { return m_status->text(); }

void ExportDialog::browse() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export into folder"), folder());
  if (!dir.isEmpty()) setFolder(dir);
}

bool ExportDialog::startExport() {
  if (m_worker->isRunning() || folder().isEmpty()) return false;
  const QDir dir(folder());
  m_force = false;
  if (dir.exists() && !dir.isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System)) {
    if (!m_confirm(folder())) return false;
    m_force = true;
  }
  if (!m_worker->start(m_input, params(), folder().toStdString())) return false;
  m_progress->setRange(0, 0);
  m_status->setText(tr("Exporting…"));
  setRunning(true);
  return true;
}

void ExportDialog::setRunning(bool running) {
  m_buttons->button(QDialogButtonBox::Cancel)->setText(running ? tr("Cancel") : tr("Close"));
  updateEnabled();
}

void ExportDialog::reject() {
  if (m_worker->isRunning()) {
    m_worker->cancel();
    m_status->setText(tr("Cancelling…"));
    return;
  }
  QDialog::reject();
}

void ExportDialog::onFinished(const QStringList& files, const QStringList& warnings, double seconds) {
  setRunning(false);
  m_progress->setRange(0, 1);
  m_progress->setValue(1);
  QString text = tr("Exported %n file(s) to %1 in %2 s.", nullptr, int(files.size()))
                     .arg(QDir::toNativeSeparators(folder()))
                     .arg(seconds, 0, 'f', 1);
  if (!warnings.isEmpty()) text += QLatin1Char('\n') + warnings.join(QLatin1Char('\n'));
  m_status->setText(text);
  Q_EMIT exportFinished(files);
}

void ExportDialog::onFailed(const QString& message) {
  setRunning(false);
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
  m_status->setText(message);
  m_showError(message);
}

void ExportDialog::onCancelled() {
  setRunning(false);
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
  m_status->setText(tr("Cancelled; nothing was written."));
}

}  // namespace wsi::ui
