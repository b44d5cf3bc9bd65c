#include "ui/roi/RoiModel.h"

#include <QUndoCommand>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/RoiBoxText.h"

namespace wsi::ui {
namespace {

class AddRoiCommand : public QUndoCommand {
 public:
  AddRoiCommand(RoiModel* model, int index, RoiItem item)
      : QUndoCommand(RoiModel::tr("Add %1").arg(item.name)), m_model(model), m_index(index), m_item(item) {}
  void redo() override { m_model->insertRaw(m_index, m_item); }
  void undo() override { m_model->removeRaw(m_index); }

 private:
  RoiModel* m_model;
  int m_index;
  RoiItem m_item;
};

class RemoveRoiCommand : public QUndoCommand {
 public:
  RemoveRoiCommand(RoiModel* model, int index)
      : QUndoCommand(RoiModel::tr("Delete %1").arg(model->item(index).name)), m_model(model), m_index(index),
        m_item(model->item(index)) {}
  void redo() override { m_model->removeRaw(m_index); }
  void undo() override { m_model->insertRaw(m_index, m_item); }

 private:
  RoiModel* m_model;
  int m_index;
  RoiItem m_item;
};

class EditRoiCommand : public QUndoCommand {
 public:
  EditRoiCommand(RoiModel* model, int index, RoiItem after, const QString& text)
      : QUndoCommand(text), m_model(model), m_index(index), m_before(model->item(index)), m_after(after) {}
  void redo() override { m_model->replaceRaw(m_index, m_after); }
  void undo() override { m_model->replaceRaw(m_index, m_before); }

 private:
  RoiModel* m_model;
  int m_index;
  RoiItem m_before, m_after;
};

const QColor kPalette[] = {QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
                           QColor(148, 103, 189), QColor(23, 190, 207), QColor(227, 119, 194), QColor(188, 189, 34)};

}  // namespace

RoiModel::RoiModel(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {}

std::vector<RoiSpec> RoiModel::specs() const {
  std::vector<RoiSpec> out;
  for (const RoiItem& r : m_items) {
    out.push_back(RoiSpec{r.name.toStdString(), cv::Rect(r.box0.x(), r.box0.y(), r.box0.width(), r.box0.height())});
  }
  return out;
}

void RoiModel::setSelected(int index) {
  if (index < -1 || index >= count()) index = -1;
  if (index == m_selected) return;
  m_selected = index;
  Q_EMIT selectionChanged(index);
}

void RoiModel::setReference(QSize size0, std::optional<double> mpp) {
  m_bounds = size0;
  m_mpp = mpp;
  Q_EMIT changed();
}

QRect RoiModel::clampBox(QRect box) const {
  box = box.normalized();
  if (m_bounds.isEmpty()) return box;
  return box.intersected(QRect(QPoint(0, 0), m_bounds));
}

bool RoiModel::tooSmall(const QRect& box) {
  if (box.width() >= kMinSide && box.height() >= kMinSide) return false;
  const QString size = tr("%1 × %2 px").arg(std::max(0, box.width())).arg(std::max(0, box.height()));
  Q_EMIT rejected(box.isEmpty()
                      ? tr("An ROI needs an area inside the slide: this box has none.")
                      : tr("An ROI must be at least %1 × %1 level-0 px: %2 is too small.").arg(kMinSide).arg(size));
  return true;
}

void RoiModel::undo() {
  if (m_undo->canUndo() && mayEdit()) m_undo->undo();
}

void RoiModel::redo() {
  if (m_undo->canRedo() && mayEdit()) m_undo->redo();
}

bool RoiModel::addRoi(QRect box0, QString name) {
  const QRect box = clampBox(box0);
  if (tooSmall(box) || !mayEdit()) return false;
  if (name.isEmpty()) {
    std::vector<std::string> taken;
    for (const RoiItem& r : m_items) taken.push_back(r.name.toStdString());
    name = QString::fromStdString(defaultRoiName(count() + 1, taken));
  }
  m_undo->push(new AddRoiCommand(this, count(), RoiItem{name, box, nextColour()}));
  return true;
}

void RoiModel::removeRoi(int index) {
  if (index < 0 || index >= count() || !mayEdit()) return;
  m_undo->push(new RemoveRoiCommand(this, index));
}

void RoiModel::setBox(int index, QRect box0) {
  if (index < 0 || index >= count()) return;
  RoiItem after = item(index);
  after.box0 = clampBox(box0);
  if (after.box0 == item(index).box0 || tooSmall(after.box0) || !mayEdit()) return;
  m_undo->push(new EditRoiCommand(this, index, after, tr("Change %1").arg(after.name)));
}

void RoiModel::rename(int index, const QString& name) {
  if (index < 0 || index >= count() || name.trimmed().isEmpty() || name == item(index).name || !mayEdit()) return;
  RoiItem after = item(index);
  after.name = name.trimmed();
  m_undo->push(new EditRoiCommand(this, index, after, tr("Rename to %1").arg(after.name)));
}

void RoiModel::reset(std::vector<RoiItem> items) {
  m_undo->clear();
  m_items = std::move(items);
  for (RoiItem& r : m_items) {
    if (!r.colour.isValid()) r.colour = kPalette[(&r - m_items.data()) % std::size(kPalette)];
  }
  m_selected = -1;
  Q_EMIT changed();
  Q_EMIT selectionChanged(-1);
}

QString RoiModel::boxText(int index) const {
  const QRect b = item(index).box0;
  return tr("x %1, y %2, %3 × %4 px").arg(b.x()).arg(b.y()).arg(b.width()).arg(b.height());
}

QString RoiModel::sizeText(int index) const {
  const QRect b = item(index).box0;
  const QString px = tr("%1 × %2 px").arg(b.width()).arg(b.height());
  if (!m_mpp) return px;
  return tr("%1 (%2 × %3 µm)").arg(px).arg(b.width() * *m_mpp, 0, 'f', 0).arg(b.height() * *m_mpp, 0, 'f', 0);
}

QColor RoiModel::paletteColour(size_t i) { return kPalette[i % std::size(kPalette)]; }

QColor RoiModel::colourOf(const std::string& name, size_t fallbackIndex) const {
  for (const RoiItem& r : m_items)
    if (r.name.toStdString() == name && r.colour.isValid()) return r.colour;
  return paletteColour(fallbackIndex);
}

QColor RoiModel::nextColour() const {
  for (const QColor& c : kPalette) {
    if (std::none_of(m_items.begin(), m_items.end(), [&](const RoiItem& r) { return r.colour == c; })) return c;
  }
  return kPalette[m_items.size() % std::size(kPalette)];
}

void RoiModel::insertRaw(int index, RoiItem item) {
  m_items.insert(m_items.begin() + index, std::move(item));
  Q_EMIT changed();
  setSelected(index);
}

void RoiModel::removeRaw(int index) {
  m_items.erase(m_items.begin() + index);
  m_selected = -1;
  Q_EMIT changed();
  Q_EMIT selectionChanged(-1);
}

void RoiModel::replaceRaw(int index, RoiItem item) {
  m_items[static_cast<size_t>(index)] = std::move(item);
  Q_EMIT changed();
}

}  // namespace wsi::ui
