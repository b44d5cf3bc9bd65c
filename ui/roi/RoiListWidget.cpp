#include "ui/roi/RoiListWidget.h"

#include <QHeaderView>
#include <QMenu>
#include <QPixmap>
#include <QRegularExpression>

#include "ui/roi/RoiModel.h"

namespace wsi::ui {
namespace {
QIcon swatch(const QColor& c) {
  QPixmap pm(14, 14);
  pm.fill(c);
  return QIcon(pm);
}
}  // namespace

RoiListWidget::RoiListWidget(RoiModel* model, QWidget* parent) : QTreeWidget(parent), m_model(model) {
  setColumnCount(3);
  setHeaderLabels({tr("Name"), tr("Box (level-0 px)"), tr("Size")});
  setRootIsDecorated(false);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  setContextMenuPolicy(Qt::CustomContextMenu);
  header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(m_model, &RoiModel::changed, this, &RoiListWidget::rebuild);
  connect(m_model, &RoiModel::selectionChanged, this, [this](int index) {
    if (m_updating) return;
    m_updating = true;
    setCurrentItem(index >= 0 ? topLevelItem(index) : nullptr);
    if (index < 0) clearSelection();
    m_updating = false;
  });
  connect(this, &QTreeWidget::itemSelectionChanged, this, [this] {
    if (m_updating) return;
    const auto sel = selectedItems();
    m_model->setSelected(sel.isEmpty() ? -1 : indexOfTopLevelItem(sel.front()));
  });
  connect(this, &QTreeWidget::itemChanged, this, &RoiListWidget::onItemChanged);
  connect(this, &QWidget::customContextMenuRequested, this, &RoiListWidget::onContextMenu);
  rebuild();
}

void RoiListWidget::rebuild() {
  m_updating = true;
  clear();
  for (int i = 0; i < m_model->count(); ++i) {
    auto* item = new QTreeWidgetItem(this);
    item->setText(0, m_model->item(i).name);
    item->setIcon(0, swatch(m_model->item(i).colour));
    item->setText(1, m_model->boxText(i));
    item->setText(2, m_model->sizeText(i));
    item->setFlags(item->flags() | Qt::ItemIsEditable);
  }
  if (m_model->selected() >= 0) setCurrentItem(topLevelItem(m_model->selected()));
  m_updating = false;
}

void RoiListWidget::onItemChanged(QTreeWidgetItem* item, int column) {
  if (m_updating || (column != 0 && column != 1)) return;
  const int index = indexOfTopLevelItem(item);
  if (column == 1) {
    // Typed coordinates: the first four integers are x, y, w, h (level-0 px).
    const QString text = item->text(1);
    QMetaObject::invokeMethod(
        this, [this, index, text] { applyTypedBox(index, text); }, Qt::QueuedConnection);
    return;
  }
  const QString name = item->text(0);
  // Rename after the editor has closed: the model rebuilds this list.
  QMetaObject::invokeMethod(
      this,
      [this, index, name] {
        if (index < 0 || index >= m_model->count()) return;
        m_model->rename(index, name);
        if (m_model->item(index).name != name.trimmed()) rebuild();  // rejected (empty): show the old name
      },
      Qt::QueuedConnection);
}

void RoiListWidget::applyTypedBox(int index, const QString& text) {
  if (index < 0 || index >= m_model->count()) return;
  std::vector<int> v;
  QRegularExpressionMatchIterator it = QRegularExpression(QStringLiteral("\\d+")).globalMatch(text);
  while (it.hasNext() && v.size() < 4) v.push_back(it.next().captured().toInt());
  const QRect before = m_model->item(index).box0;
  if (v.size() == 4 && v[2] > 0 && v[3] > 0) m_model->setBox(index, QRect(v[0], v[1], v[2], v[3]));
  if (m_model->item(index).box0 == before) rebuild();  // not a valid box: show the old one
}

void RoiListWidget::onContextMenu(const QPoint& pos) {
  const int index = indexOfTopLevelItem(itemAt(pos));
  if (index < 0) return;
  QMenu menu(this);
  menu.addAction(tr("Rename"), this, [this, index] { editItem(topLevelItem(index), 0); });
  menu.addAction(tr("Delete"), this, [this, index] { m_model->removeRoi(index); });
  menu.exec(viewport()->mapToGlobal(pos));
}

}  // namespace wsi::ui
