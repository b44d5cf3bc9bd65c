#pragma once
// The ROI list of the side panel: name (editable by double-click), box in level-0 px (editable:
// type exact coordinates "x, y, w, h"), size in px and µm, colour swatch. Selection follows the
// model both ways.
#include <QTreeWidget>

namespace wsi::ui {

class RoiModel;

class RoiListWidget : public QTreeWidget {
  Q_OBJECT
 public:
  explicit RoiListWidget(RoiModel* model, QWidget* parent = nullptr);

 private:
  void rebuild();
  void onItemChanged(QTreeWidgetItem* item, int column);
  void onContextMenu(const QPoint& pos);
  void applyTypedBox(int index, const QString& text);

  RoiModel* m_model;
  bool m_updating = false;
};

}  // namespace wsi::ui
