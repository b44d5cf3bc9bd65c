#pragma once
// The ROI list of the side panel: name (editable by double-click), box in level-0 px, size in px
// and µm, colour swatch. Selection follows the model both ways; Delete removes the selected ROI.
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

  RoiModel* m_model;
  bool m_updating = false;
};

}  // namespace wsi::ui
