// The controls of the alignment check (construction and wiring); the behaviour is in
// AlignmentCheckView.cpp.
#include <QComboBox>
#include <QDockWidget>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QScreen>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "ui/check/AlignmentCheckView.h"
#include "ui/check/CheckCanvas.h"
#include "ui/check/MaskEditor.h"

namespace wsi::ui {
namespace {

QToolButton* button(const QString& text, const QString& tip, QWidget* parent, bool checkable = false) {
  auto* b = new QToolButton(parent);
  b->setText(text);
  b->setToolTip(tip);
  b->setCheckable(checkable);
  return b;
}

}  // namespace

QWidget* AlignmentCheckView::buildNavigationRow() {
  auto* row = new QWidget(this);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  m_roiBox = new QComboBox(row);
  m_roiBox->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  m_roiBox->setToolTip(tr("The registered ROI to check, or the whole stack at low magnification"));
  m_prev = button(tr("◀"), tr("Previous section (PgUp or [)"), row);
  m_next = button(tr("▶"), tr("Next section (PgDn or ])"), row);
  m_modeBox = new QComboBox(row);
  m_modeBox->addItem(tr("Side by side (S)"), int(CheckMode::SideBySide));
  m_modeBox->addItem(tr("Blend (B)"), int(CheckMode::Blend));
  m_modeBox->addItem(tr("Checkerboard (C)"), int(CheckMode::Checkerboard));
  m_modeBox->addItem(tr("Difference (D)"), int(CheckMode::Difference));
  m_modeBox->addItem(tr("Flicker (F)"), int(CheckMode::Flicker));
  m_blendSlider = new QSlider(Qt::Horizontal, row);
  m_blendSlider->setRange(0, 100);
  m_blendSlider->setValue(50);
  m_blendSlider->setMaximumWidth(120);
  m_blendSlider->setToolTip(tr("Blend: weight of this section against the previous one"));
  m_tileSpin = new QSpinBox(row);
  m_tileSpin->setRange(4, 1024);
  m_tileSpin->setValue(m_tile);
  m_tileSpin->setSuffix(tr(" px"));
  m_tileSpin->setToolTip(tr("Checkerboard tile size (rendered px)"));
  m_resolutionBox = new QComboBox(row);
  m_resolutionBox->setToolTip(tr("Resolution of the ROI render (level-0 px per shown px)"));
  m_resolutionBox->addItem(tr("Auto (≤ 2048 px)"), 0.0);
  for (double ds : {1.0, 2.0, 4.0, 8.0, 16.0}) m_resolutionBox->addItem(tr("1:%1").arg(ds), ds);
  m_fit = button(tr("Fit"), tr("Fit the image to the view (wheel zooms, drag pans)"), row);
  auto* actual = button(tr("1:1"), tr("One screen pixel per rendered pixel"), row);
  connect(actual, &QToolButton::clicked, this, [this] { m_canvas->setZoom(1); });
  m_zoomLabel = new QLabel(row);
  m_detach = button(tr("Detach"), tr("Show the alignment check in its own large window"), row);
  h->addWidget(m_roiBox);
  h->addWidget(m_prev);
  h->addWidget(m_next);
  h->addWidget(m_modeBox);
  h->addWidget(m_blendSlider);
  h->addWidget(m_tileSpin);
  h->addWidget(m_resolutionBox);
  h->addWidget(m_fit);
  h->addWidget(actual);
  h->addWidget(m_zoomLabel);
  h->addStretch(1);
  h->addWidget(m_detach);
  return row;
}

QWidget* AlignmentCheckView::buildEditRow() {
  auto* row = new QWidget(this);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  m_sectionLabel = new QLabel(row);
  m_edit =
      button(tr("Edit lumen"), tr("Paint the lumen mask of this section with the brush (Shift: erase)"), row, true);
  m_erase = button(tr("Eraser"), tr("The brush erases (the same as holding Shift)"), row, true);
  m_radiusSpin = new QSpinBox(row);
  m_radiusSpin->setRange(1, 500);
  m_radiusSpin->setValue(m_radius);
  m_radiusSpin->setPrefix(tr("radius "));
  m_radiusSpin->setSuffix(tr(" px"));
  m_undo = button(tr("Undo"), tr("Undo the last stroke (Ctrl+Z in the view)"), row);
  m_redo = button(tr("Redo"), tr("Redo (Ctrl+Shift+Z or Ctrl+Y in the view)"), row);
  h->addStretch(1);
  h->addWidget(m_edit);
  h->addWidget(m_erase);
  h->addWidget(m_radiusSpin);
  h->addWidget(m_undo);
  h->addWidget(m_redo);
  return row;
}

void AlignmentCheckView::buildControls() {
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(4, 4, 4, 4);
  m_stale = new QLabel(this);
  m_stale->setWordWrap(true);
  m_stale->setStyleSheet(
      QStringLiteral("background: #fff3c4; color: #6b4e00; padding: 4px; border: 1px solid #e0c060"));
  m_stale->hide();
  v->addWidget(m_stale);
  // Rows and labels never widen the dock (long file names, mode-dependent controls): they are
  // clipped or wrapped instead, so the slide view keeps its room.
  for (QWidget* row : {buildNavigationRow(), buildEditRow()}) {
    row->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    v->addWidget(row);
  }
  m_sectionLabel->setWordWrap(true);
  v->addWidget(m_sectionLabel);
  m_canvas = new CheckCanvas(this);
  m_canvas->setPlaceholder(tr("Register the stack to check the alignment here."));
  m_pairFlags = new QLabel(this);
  m_pairFlags->setWordWrap(true);
  m_flagList = new QListWidget(this);
  m_flagList->setToolTip(tr("Flagged pairs; click one to show it"));
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(m_canvas);
  split->addWidget(m_flagList);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 0);
  split->setSizes({600, 70});
  m_flagList->setMinimumHeight(40);
  v->addWidget(split, 1);
  v->addWidget(m_pairFlags);
  m_status = new QLabel(this);
  v->addWidget(m_status);
  for (QLabel* l : {m_stale, m_sectionLabel, m_pairFlags, m_status})
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  m_flicker = new QTimer(this);
  m_flicker->setInterval(500);  // two changes a second
  m_undo->setEnabled(false);
  m_redo->setEnabled(false);
}

void AlignmentCheckView::connectControls() {
  connect(m_roiBox, &QComboBox::activated, this, [this](int i) { setRoi(m_roiBox->itemData(i).toInt()); });
  connect(m_prev, &QToolButton::clicked, this, [this] { setSection(m_section - 1); });
  connect(m_next, &QToolButton::clicked, this, [this] { setSection(m_section + 1); });
  connect(m_modeBox, &QComboBox::activated, this,
          [this](int i) { setMode(CheckMode(m_modeBox->itemData(i).toInt())); });
  connect(m_blendSlider, &QSlider::valueChanged, this, [this](int v) { setBlend(v / 100.0); });
  connect(m_tileSpin, &QSpinBox::valueChanged, this, &AlignmentCheckView::setTileSize);
  connect(m_resolutionBox, &QComboBox::activated, this,
          [this](int i) { setResolution(m_resolutionBox->itemData(i).toDouble()); });
  connect(m_fit, &QToolButton::clicked, m_canvas, &CheckCanvas::fit);
  connect(m_canvas, &CheckCanvas::zoomChanged, this,
          [this](double z) { m_zoomLabel->setText(tr("%1 %").arg(qRound(z * 100))); });
  connect(m_detach, &QToolButton::clicked, this, &AlignmentCheckView::detach);
  connect(m_edit, &QToolButton::toggled, this, &AlignmentCheckView::setEditing);
  connect(m_erase, &QToolButton::toggled, this, &AlignmentCheckView::setEraser);
  connect(m_radiusSpin, &QSpinBox::valueChanged, this, &AlignmentCheckView::setBrushRadius);
  connect(m_undo, &QToolButton::clicked, this, &AlignmentCheckView::undo);
  connect(m_redo, &QToolButton::clicked, this, &AlignmentCheckView::redo);
  connect(m_editor->undoStack(), &QUndoStack::canUndoChanged, m_undo, &QToolButton::setEnabled);
  connect(m_editor->undoStack(), &QUndoStack::canRedoChanged, m_redo, &QToolButton::setEnabled);
  connect(m_canvas, &CheckCanvas::navigate, this, [this](int d) { setSection(m_section + d); });
  connect(m_canvas, &CheckCanvas::modeRequested, this, &AlignmentCheckView::setMode);
  connect(m_canvas, &CheckCanvas::undoRequested, this, &AlignmentCheckView::undo);
  connect(m_canvas, &CheckCanvas::redoRequested, this, &AlignmentCheckView::redo);
  connect(m_canvas, &CheckCanvas::strokeStarted, this, [this](QPointF p, bool e) { onStroke(p, e, true); });
  connect(m_canvas, &CheckCanvas::strokeMoved, this, [this](QPointF p, bool e) { onStroke(p, e, false); });
  connect(m_canvas, &CheckCanvas::strokeFinished, m_editor, &MaskEditor::endStroke);
  connect(m_flagList, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { setSection(item->data(Qt::UserRole).toInt()); });
  connect(m_flagList, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { setSection(item->data(Qt::UserRole).toInt()); });
  connect(m_flicker, &QTimer::timeout, this, [this] {
    m_flickerCurrent = !m_flickerCurrent;
    refresh();
  });
}

void AlignmentCheckView::detach() {
  for (QWidget* w = parentWidget(); w; w = w->parentWidget()) {
    auto* dock = qobject_cast<QDockWidget*>(w);
    if (!dock) continue;
    dock->setFloating(true);
    const QRect screen = dock->screen() ? dock->screen()->availableGeometry() : QRect(0, 0, 1280, 900);
    dock->setGeometry(
        screen.adjusted(screen.width() / 10, screen.height() / 10, -screen.width() / 10, -screen.height() / 10));
    return;
  }
}

}  // namespace wsi::ui
