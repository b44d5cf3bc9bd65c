#include "ui/check/AlignmentCheckView.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <algorithm>

#include "core/common/RoiBoxText.h"
#include "ui/check/CheckCanvas.h"
#include "ui/check/MaskContours.h"
#include "ui/check/MaskEditor.h"
#include "ui/check/SectionRenderer.h"
#include "ui/common/PairFlags.h"

namespace wsi::ui {
namespace {

QString fileName(const std::string& path) { return QFileInfo(QString::fromStdString(path)).fileName(); }

// An Indexed8 view of a 0/255 mask, translucent yellow inside; keeps the Mat alive.
QImage maskOverlay(const cv::Mat& mask) {
  if (mask.empty()) return {};
  auto* keep = new cv::Mat(mask);
  QImage img(
      keep->data, keep->cols, keep->rows, static_cast<qsizetype>(keep->step), QImage::Format_Indexed8,
      [](void* m) { delete static_cast<cv::Mat*>(m); }, keep);
  QList<QRgb> colours(256, 0x00000000);
  colours[255] = qRgba(255, 230, 0, 90);
  img.setColorTable(colours);
  return img;
}

}  // namespace

AlignmentCheckView::AlignmentCheckView(QWidget* parent)
    : QWidget(parent), m_renderer(new SectionRenderer(this)), m_editor(new MaskEditor(this)),
      m_contours(new ContourCache(this)) {
  buildControls();
  connectControls();
  routeKeysToCanvas();
  connect(m_renderer, &SectionRenderer::sectionReady, this, [this](int s) {
    if (s == m_section || s == m_section - 1) refresh();
  });
  connect(m_contours, &ContourCache::ready, this, &AlignmentCheckView::refresh);
  connect(m_editor, &MaskEditor::sectionEdited, this, &AlignmentCheckView::refresh);
  connect(m_editor, &MaskEditor::masksReset, this, &AlignmentCheckView::refresh);
  setMode(m_mode);
  rebuildFrame();
}

AlignmentCheckView::~AlignmentCheckView() = default;

// The canvas's keys (sections, modes, undo/redo) work wherever the focus is inside the view: every
// other child hands them to the canvas, before the main window's shortcuts (PgUp/PgDn, F and
// Ctrl+Z are bound there too, so a second QShortcut would only make them ambiguous) and before the
// child's own use of them (combo box search, spin box and list page steps). Text fields keep theirs.
void AlignmentCheckView::routeKeysToCanvas() {
  for (QWidget* w : findChildren<QWidget*>())
    if (w != m_canvas) w->installEventFilter(this);
}

bool AlignmentCheckView::eventFilter(QObject* watched, QEvent* e) {
  const bool key = e->type() == QEvent::ShortcutOverride || e->type() == QEvent::KeyPress;
  auto* w = key ? qobject_cast<QWidget*>(watched) : nullptr;
  if (w && w->window() == window() && !qobject_cast<QLineEdit*>(w) &&
      m_canvas->handlesKey(static_cast<QKeyEvent*>(e))) {
    if (e->type() == QEvent::KeyPress) QCoreApplication::sendEvent(m_canvas, e);
    e->accept();  // a ShortcutOverride accepted here: no shortcut, the key press comes to this filter
    return true;
  }
  return QWidget::eventFilter(watched, e);
}

int AlignmentCheckView::sections() const { return m_frame ? m_frame->sections() : 0; }

void AlignmentCheckView::setRegistration(std::shared_ptr<const StackRegistration> registration) {
  m_registration = std::move(registration);
  m_roiBox->clear();
  if (m_registration) {
    for (size_t i = 0; i < m_registration->rois.size(); ++i) {
      const QString name = QString::fromStdString(m_registration->rois[i].name);  // already "ROI 1", "vessel 2"…
      m_roiBox->addItem(name.isEmpty() ? QString::fromStdString(defaultRoiName(int(i) + 1, {})) : name, int(i));
    }
    m_roiBox->addItem(tr("Whole stack, merged field (low magnification)"), -1);
    m_roiBox->addItem(tr("Whole stack, whole-tissue transform (low magnification)"), -2);
  }
  const int rois = m_registration ? int(m_registration->rois.size()) : 0;
  // A new registration shows the first ROI unless the whole stack was chosen.
  m_roi = rois == 0 ? -1 : (m_wantWhole ? m_wholeItem : std::clamp(m_roi, 0, rois - 1));
  m_roiBox->setCurrentIndex(std::max(0, m_roiBox->findData(m_roi)));
  m_section = m_registration ? std::clamp(m_section, 0, std::max(0, int(m_registration->files.size()) - 1)) : 0;
  rebuildFrame();
}

void AlignmentCheckView::setMasks(std::vector<RegisteredMasks> masks) { m_editor->setMasks(std::move(masks)); }

void AlignmentCheckView::setStaleText(const QString& text) {
  m_stale->setText(text);
  m_stale->setVisible(!text.isEmpty());
}

QString AlignmentCheckView::staleText() const { return m_stale->isHidden() ? QString() : m_stale->text(); }

void AlignmentCheckView::setDiceSeries(std::vector<DiceSeries> series) {
  m_dice = std::move(series);
  fillFlagList();
  updateLabels();
}

void AlignmentCheckView::setRoi(int roi) {
  if (!m_registration) return;
  m_roi = std::clamp(roi, -2, int(m_registration->rois.size()) - 1);
  m_wantWhole = m_roi < 0;
  if (m_wantWhole) m_wholeItem = m_roi;
  m_roiBox->setCurrentIndex(std::max(0, m_roiBox->findData(m_roi)));
  rebuildFrame();
}

void AlignmentCheckView::setSection(int section) {
  const int n = sections();
  if (n == 0) return;
  const int s = std::clamp(section, 0, n - 1);
  if (s == m_section) return;
  if (m_editor->stroking()) m_editor->endStroke();
  m_section = s;
  m_flickerCurrent = true;
  refresh();
  Q_EMIT sectionChanged(s);
}

void AlignmentCheckView::setMode(CheckMode mode) {
  m_mode = mode;
  m_modeBox->setCurrentIndex(m_modeBox->findData(int(mode)));
  m_blendSlider->setVisible(mode == CheckMode::Blend);
  m_tileSpin->setVisible(mode == CheckMode::Checkerboard);
  if (mode == CheckMode::Flicker && isVisible()) m_flicker->start();
  else m_flicker->stop();
  m_flickerCurrent = true;
  refresh();
}

void AlignmentCheckView::setBlend(double weight) {
  m_blend = std::clamp(weight, 0.0, 1.0);
  const QSignalBlocker block(m_blendSlider);
  m_blendSlider->setValue(qRound(m_blend * 100));
  refresh();
}

void AlignmentCheckView::setTileSize(int px) {
  m_tile = std::max(1, px);
  const QSignalBlocker block(m_tileSpin);
  m_tileSpin->setValue(m_tile);
  refresh();
}

void AlignmentCheckView::setResolution(double downsample) {
  m_resolution = std::max(0.0, downsample);
  m_resolutionBox->setCurrentIndex(std::max(0, m_resolutionBox->findData(m_resolution)));
  if (m_roi >= 0) rebuildFrame();
}

void AlignmentCheckView::setEditing(bool on) {
  const bool allowed = on && m_frame && !m_frame->whole();
  const QSignalBlocker block(m_edit);
  m_edit->setChecked(allowed);
  m_canvas->setEditing(allowed);
  if (allowed) m_canvas->setFocus();
  refresh();
}

void AlignmentCheckView::setEraser(bool on) {
  m_eraser = on;
  const QSignalBlocker block(m_erase);
  m_erase->setChecked(on);
}

void AlignmentCheckView::setBrushRadius(int imagePx) {
  m_radius = std::max(1, imagePx);
  const QSignalBlocker block(m_radiusSpin);
  m_radiusSpin->setValue(m_radius);
  m_canvas->setBrushRadius(m_radius);
}

void AlignmentCheckView::undo() {
  if (!m_editor->stroking()) m_editor->undoStack()->undo();
}

void AlignmentCheckView::redo() {
  if (!m_editor->stroking()) m_editor->undoStack()->redo();
}

void AlignmentCheckView::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (m_mode == CheckMode::Flicker) m_flicker->start();
  refresh();
}

void AlignmentCheckView::hideEvent(QHideEvent* e) {
  QWidget::hideEvent(e);
  m_flicker->stop();
  if (m_editor->stroking()) m_editor->endStroke();
  if (m_editor->commitPending()) m_editor->commitNow();  // closing the window does not lose the last stroke
}

const RoiSpec* AlignmentCheckView::currentRoi() const {
  if (!m_registration || !m_frame || m_frame->whole()) return nullptr;
  return &m_registration->rois.at(static_cast<size_t>(m_frame->roi));
}

void AlignmentCheckView::rebuildFrame() {
  if (m_editor->stroking()) m_editor->endStroke();
  if (!m_registration || m_registration->files.empty()) {
    m_frame.reset();
  } else {
    auto f = std::make_shared<CheckFrame>(m_roi >= 0 ? roiFrame(*m_registration, m_roi, m_resolution)
                                                     : wholeFrame(*m_registration, 1500, m_roi == -1));
    f->generation = ++m_generation;
    m_frame = std::move(f);
  }
  m_renderer->setFrame(m_frame);
  m_edit->setEnabled(m_frame && !m_frame->whole());
  m_resolutionBox->setEnabled(m_frame && !m_frame->whole());  // the whole stack is always fitted
  if (!m_edit->isEnabled()) setEditing(false);
  fillFlagList();
  refresh();
}

void AlignmentCheckView::requestRenders() {
  const int s = m_section;
  m_renderer->request({s, s - 1, s + 1, s - 2 >= 0 ? s - 2 : s + 2});
}

void AlignmentCheckView::fillContours(CheckContent& c, const RoiSpec& roi) const {
  const RegisteredMasks* masks = m_editor->masksFor(roi);
  if (!masks) return;
  c.maskScale = masks->downsample / m_frame->downsample;
  c.maskOrigin = QPointF((masks->box0.x - m_frame->rect0.x) / m_frame->downsample,
                         (masks->box0.y - m_frame->rect0.y) / m_frame->downsample);
  const cv::Mat cur = m_editor->mask(roi, m_section), prev = m_editor->mask(roi, m_section - 1);
  if (const auto* p = m_contours->get(prev)) c.contoursPrevious = *p;
  if (!m_editor->stroking()) {  // the mask being painted changes in place: outlined at the end
    if (const auto* p = m_contours->get(cur)) c.contoursCurrent = *p;
  }
  if (m_canvas->editing()) c.editMask = maskOverlay(cur);
}

void AlignmentCheckView::refresh() {
  updateLabels();
  if (!m_frame) {
    m_canvas->setContent({});
    return;
  }
  if (isVisible()) requestRenders();  // a hidden dock costs nothing
  CheckContent c;
  const cv::Size size = m_frame->imageSize();
  c.imageSize = QSize(size.width, size.height);
  c.current = m_renderer->result(m_section).image;
  if (m_section > 0) c.previous = m_renderer->result(m_section - 1).image;
  c.mode = m_mode;
  c.blend = m_blend;
  c.tile = m_tile;
  c.flickerCurrent = m_flickerCurrent;
  if (const RoiSpec* roi = currentRoi()) fillContours(c, *roi);
  m_canvas->setPlaceholder(c.current ? QString() : tr("Rendering section %1…").arg(m_section + 1));
  m_canvas->setContent(std::move(c));
}

bool AlignmentCheckView::settled() const {
  if (!m_frame) return true;
  auto done = [this](int s) {
    const RenderedSection r = m_renderer->result(s);
    return r.image || !r.error.isEmpty();
  };
  if (!done(m_section) || (m_section > 0 && !done(m_section - 1))) return false;
  const RoiSpec* roi = currentRoi();
  if (!roi || !m_editor->masksFor(*roi)) return true;
  for (int s : {m_section, m_section - 1})
    if (s >= 0 && !m_contours->get(m_editor->mask(*roi, s))) return false;
  return true;
}

void AlignmentCheckView::updateLabels() {
  const int n = sections();
  m_prev->setEnabled(m_section > 0);
  m_next->setEnabled(m_section + 1 < n);
  if (!m_frame) {
    m_sectionLabel->clear();
    m_pairFlags->clear();
    m_status->clear();
    return;
  }
  const QString cur = fileName(m_frame->files[static_cast<size_t>(m_section)]);
  m_sectionLabel->setText(
      m_section > 0
          ? tr("Section %1 / %2: %3 (green) over %4 (blue)")
                .arg(m_section + 1)
                .arg(n)
                .arg(cur, fileName(m_frame->files[static_cast<size_t>(m_section - 1)]))
          : tr("Section %1 / %2: %3 (the first: nothing to compare with)").arg(m_section + 1).arg(n).arg(cur));
  QStringList flags;
  if (const PairReport* pair = m_section > 0 ? findPair(*m_registration, m_section - 1, m_section) : nullptr)
    for (const PairFlag& f : pairFlags(*pair, m_frame->roi)) flags << f.text;
  if (const RoiSpec* roi = m_section > 0 ? currentRoi() : nullptr)
    for (const PairFlag& f : diceFlags(m_dice, roi->name, m_section - 1))
      flags << flagKindName(f.kind) + QStringLiteral(": ") + f.text;
  m_pairFlags->setText(
      flags.isEmpty() ? (m_section > 0 ? tr("Pair %1–%2: no flags").arg(m_section).arg(m_section + 1) : QString())
                      : tr("Pair %1–%2: %3").arg(m_section).arg(m_section + 1).arg(flags.join(QStringLiteral("; "))));
  m_pairFlags->setStyleSheet(flags.isEmpty() ? QString() : QStringLiteral("color: #b00000; font-weight: bold"));
  const RenderedSection r = m_renderer->result(m_section);
  const cv::Size size = m_frame->imageSize();
  if (!r.error.isEmpty()) m_status->setText(tr("Cannot render section %1: %2").arg(m_section + 1).arg(r.error));
  else if (r.image)
    m_status->setText(tr("%1 × %2 px at 1:%3, rendered in %4 ms")
                          .arg(size.width)
                          .arg(size.height)
                          .arg(m_frame->downsample)
                          .arg(qRound(r.milliseconds)));
  else m_status->setText(tr("Rendering…"));
}

void AlignmentCheckView::fillFlagList() {
  m_flagList->clear();
  if (!m_registration || !m_frame) return;
  for (int s = 1; s < m_frame->sections(); ++s) {
    const PairReport* pair = findPair(*m_registration, s - 1, s);
    if (!pair) continue;
    std::vector<PairFlag> all = pairFlags(*pair, m_frame->roi);
    if (const RoiSpec* roi = currentRoi()) {
      const auto dice = diceFlags(m_dice, roi->name, s - 1);
      all.insert(all.end(), dice.begin(), dice.end());
    }
    for (const PairFlag& f : all) {
      auto* item = new QListWidgetItem(tr("Pair %1–%2 — %3: %4").arg(s).arg(s + 1).arg(flagKindName(f.kind), f.text),
                                       m_flagList);
      item->setData(Qt::UserRole, s);
      item->setForeground(f.kind == PairFlagKind::Failed ? QColor(176, 0, 0) : QColor(160, 90, 0));
    }
  }
  if (m_flagList->count() == 0) new QListWidgetItem(tr("No pair is flagged."), m_flagList);
}

void AlignmentCheckView::onStroke(QPointF imagePx, bool erase, bool start) {
  const RoiSpec* roi = currentRoi();
  if (!roi || !m_canvas->editing()) return;
  const double ds = m_frame->downsample;
  const cv::Point2d p0(m_frame->rect0.x + imagePx.x() * ds, m_frame->rect0.y + imagePx.y() * ds);
  if (start) {
    const std::string& ref = m_frame->files.at(static_cast<size_t>(std::max(0, m_registration->reference)));
    m_editor->beginStroke(*roi, m_frame->sections(), m_section, ds, m_renderer->mppX(ref), m_renderer->mppY(ref));
  }
  m_editor->dab(p0, m_radius * ds, erase || m_eraser);
}

}  // namespace wsi::ui
