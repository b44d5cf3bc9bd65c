#pragma once
// The stack's ROIs: boxes in level-0 px of the reference slice, each with a name and a colour.
// Every edit goes through the undo stack (add, delete, move/resize, rename) and first asks the edit
// guard (the session: a running registration must not see its ROIs change). Boxes smaller than
// kMinSide level-0 px per side are refused with rejected().
#include <QColor>
#include <QObject>
#include <QRect>
#include <QSize>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

#include "core/register/StackRegistrar.h"

class QUndoStack;

namespace wsi::ui {

struct RoiItem {
  QString name;
  QRect box0;  // level-0 px of the reference slice
  QColor colour;
};

class RoiModel : public QObject {
  Q_OBJECT
 public:
  static constexpr int kMinSide = 16;  // level-0 px: smaller boxes hold too little for a registration

  explicit RoiModel(QObject* parent = nullptr);

  // Asked before every user edit (add, delete, change, rename, undo, redo); false refuses it.
  void setEditGuard(std::function<bool()> guard) { m_guard = std::move(guard); }
  void undo();
  void redo();

  QUndoStack* undoStack() const { return m_undo; }
  int count() const { return static_cast<int>(m_items.size()); }
  const RoiItem& item(int i) const { return m_items.at(static_cast<size_t>(i)); }
  const std::vector<RoiItem>& items() const { return m_items; }
  std::vector<RoiSpec> specs() const;

  int selected() const { return m_selected; }
  void setSelected(int index);

  // The reference slice: its level-0 size bounds the boxes, its µm per pixel labels them.
  void setReference(QSize size0, std::optional<double> mpp);
  QSize bounds() const { return m_bounds; }
  std::optional<double> mpp() const { return m_mpp; }
  QRect clampBox(QRect box0) const;

  // Undoable edits. addRoi returns false (and emits rejected) for a box below kMinSide.
  bool addRoi(QRect box0, QString name = {});
  void removeRoi(int index);
  void setBox(int index, QRect box0);
  void rename(int index, const QString& name);
  // Replaces everything (a new stack, a loaded project); clears the undo history.
  void reset(std::vector<RoiItem> items = {});

  QString boxText(int index) const;   // "x 120, y 340, 600 × 400 px"
  QString sizeText(int index) const;  // "600 × 400 px (138 × 92 µm)"
  QColor nextColour() const;
  // The ROI colours, the same everywhere (boxes, list, charts, 3D): colour of the i-th ROI by default.
  static QColor paletteColour(size_t i);
  // The colour of the ROI named `name`, else paletteColour(fallbackIndex).
  QColor colourOf(const std::string& name, size_t fallbackIndex) const;

  // Used by the undo commands only.
  void insertRaw(int index, RoiItem item);
  void removeRaw(int index);
  void replaceRaw(int index, RoiItem item);

 Q_SIGNALS:
  void changed();
  void selectionChanged(int index);
  void rejected(const QString& why);  // an edit that was not made (too small a box)

 private:
  bool mayEdit() const { return !m_guard || m_guard(); }
  bool tooSmall(const QRect& box);

  std::vector<RoiItem> m_items;
  int m_selected = -1;
  QSize m_bounds;
  std::optional<double> m_mpp;
  QUndoStack* m_undo;
  std::function<bool()> m_guard;
};

}  // namespace wsi::ui
