#include "ui/main/ThumbnailStrip.h"

#include <QDir>
#include <QDropEvent>
#include <QMenu>
#include <QPainter>
#include <exception>

#include "ui/common/CoreJob.h"
#include "ui/view/TileLoader.h"

namespace wsi::ui {
namespace {
constexpr int kPathRole = Qt::UserRole + 1;
constexpr int kThumbRole = Qt::UserRole + 2;     // the thumbnail QPixmap, when loaded
constexpr int kIncludedRole = Qt::UserRole + 3;  // the inclusion last reported

QIcon placeholderIcon() {
  QPixmap pm(ThumbnailStrip::kThumbSide, ThumbnailStrip::kThumbSide);
  pm.fill(QColor(235, 235, 235));
  return QIcon(pm);
}
}  // namespace

ThumbnailStrip::ThumbnailStrip(QWidget* parent) : QListWidget(parent) {
  m_pool.setMaxThreadCount(1);
  setViewMode(QListView::IconMode);
  setFlow(QListView::LeftToRight);
  setWrapping(false);
  setMovement(QListView::Snap);
  setResizeMode(QListView::Adjust);
  setIconSize(QSize(kThumbSide, kThumbSide));
  setGridSize(QSize(kThumbSide + 24, kThumbSide + 40));
  setUniformItemSizes(true);
  setDragDropMode(QAbstractItemView::InternalMove);
  setDefaultDropAction(Qt::MoveAction);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setContextMenuPolicy(Qt::CustomContextMenu);
  setMinimumHeight(kThumbSide + 60);
  connect(this, &QWidget::customContextMenuRequested, this, &ThumbnailStrip::onContextMenu);
  connect(this, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    // Every data change lands here (icons, colours): report only a change of the checkbox.
    const bool included = item->checkState() == Qt::Checked;
    if (m_updating || item->data(kIncludedRole).toBool() == included) return;
    m_updating = true;
    item->setData(kIncludedRole, included);
    styleItem(item);
    m_updating = false;
    Q_EMIT inclusionChanged(row(item), included);
  });
  connect(this, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) { Q_EMIT sliceActivated(row(item)); });
}

ThumbnailStrip::~ThumbnailStrip() {
  // The tasks post back to this object: no task may outlive it.
  m_pool.clear();
  m_pool.waitForDone();
}

void ThumbnailStrip::setStack(const Stack& stack) {
  m_pool.clear();
  ++m_generation;
  m_loaded = 0;
  m_updating = true;
  clear();
  for (size_t i = 0; i < stack.size(); ++i) {
    const Slice& slice = stack.slice(i);
    auto* item = new QListWidgetItem(placeholderIcon(), QString::fromStdString(slice.name()), this);
    item->setData(kPathRole, QString::fromStdString(slice.path()));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsDragEnabled);
    item->setFlags(item->flags() & ~Qt::ItemIsDropEnabled);
    item->setCheckState(slice.excluded() ? Qt::Unchecked : Qt::Checked);
    item->setData(kIncludedRole, !slice.excluded());
    styleItem(item);
    const int generation = m_generation;
    const QString path = QString::fromStdString(slice.path());
    m_pool.start([this, slice, generation, path] {
      QImage image;
      QString error;
      try {
        image = TileLoader::toQImage(slice.source()->thumbnail(kThumbSide));
      } catch (const std::exception& e) {
        error = errorReason(e);  // the placeholder stays; the session excludes the slice
      } catch (...) {
        error = tr("unknown error");
      }
      QMetaObject::invokeMethod(
          this,
          [this, generation, path, image, error] {
            if (generation == m_generation) onThumbnail(path, image, error);
          },
          Qt::QueuedConnection);
    });
  }
  m_updating = false;
}

void ThumbnailStrip::syncTo(const Stack& stack) {
  m_updating = true;
  for (size_t i = 0; i < stack.size() && int(i) < count(); ++i) {
    const QString path = QString::fromStdString(stack.slice(i).path());
    for (int j = int(i); j < count(); ++j) {
      if (item(j)->data(kPathRole).toString() != path) continue;
      if (j != int(i)) insertItem(int(i), takeItem(j));
      break;
    }
    QListWidgetItem* it = item(int(i));
    const bool included = !stack.slice(i).excluded();
    if (it->data(kIncludedRole).toBool() != included) {
      it->setCheckState(included ? Qt::Checked : Qt::Unchecked);
      it->setData(kIncludedRole, included);
      styleItem(it);
    }
  }
  m_updating = false;
}

void ThumbnailStrip::onThumbnail(const QString& path, const QImage& image, const QString& error) {
  ++m_loaded;
  if (!error.isEmpty()) Q_EMIT sliceUnreadable(path, error);
  if (image.isNull()) return;
  // Centre the thumbnail on a square canvas so that every item has the same size.
  QPixmap canvas(kThumbSide, kThumbSide);
  canvas.fill(Qt::white);
  QPainter p(&canvas);
  const QImage scaled = image.scaled(kThumbSide, kThumbSide, Qt::KeepAspectRatio, Qt::SmoothTransformation);
  p.drawImage((kThumbSide - scaled.width()) / 2, (kThumbSide - scaled.height()) / 2, scaled);
  p.end();
  m_updating = true;
  for (int i = 0; i < count(); ++i) {
    if (item(i)->data(kPathRole).toString() != path) continue;
    item(i)->setData(kThumbRole, canvas);
    styleItem(item(i));
  }
  m_updating = false;
}

void ThumbnailStrip::styleItem(QListWidgetItem* item) {
  const bool included = item->checkState() == Qt::Checked;
  const bool reference = !m_referencePath.isEmpty() && item->data(kPathRole).toString() == m_referencePath;
  item->setForeground(included ? palette().text() : QBrush(Qt::gray));
  QFont font = this->font();
  font.setBold(reference);
  item->setFont(font);
  const QString path = QDir::toNativeSeparators(item->data(kPathRole).toString());
  item->setToolTip(reference ? tr("%1\nReference slice: the stack is registered onto it").arg(path) : path);
  const QVariant thumb = item->data(kThumbRole);
  QPixmap pm = thumb.isValid() ? thumb.value<QPixmap>() : placeholderIcon().pixmap(kThumbSide, kThumbSide);
  if (reference) {
    QPainter p(&pm);
    p.setPen(QPen(QColor(30, 110, 220), 6));
    p.drawRect(pm.rect().adjusted(3, 3, -3, -3));
  }
  if (!included) {
    // Excluded: faded and crossed out.
    QPainter p(&pm);
    p.fillRect(pm.rect(), QColor(255, 255, 255, 170));
    p.setPen(QPen(QColor(160, 40, 40), 3));
    p.drawLine(pm.rect().topLeft(), pm.rect().bottomRight());
    p.drawLine(pm.rect().topRight(), pm.rect().bottomLeft());
  }
  item->setIcon(QIcon(pm));
}

void ThumbnailStrip::moveSlice(int from, int to) {
  if (from < 0 || from >= count() || to < 0 || to >= count() || from == to) return;
  m_updating = true;
  QListWidgetItem* item = takeItem(from);
  insertItem(to, item);
  setCurrentRow(to);
  m_updating = false;
  Q_EMIT orderChanged(order());
}

void ThumbnailStrip::setIncluded(int r, bool included) {
  if (r < 0 || r >= count()) return;
  item(r)->setCheckState(included ? Qt::Checked : Qt::Unchecked);  // itemChanged reports it
}

void ThumbnailStrip::setReferenceRow(int r) {
  const QString path = r >= 0 && r < count() ? item(r)->data(kPathRole).toString() : QString();
  if (path == m_referencePath) return;
  m_referencePath = path;
  m_updating = true;
  for (int i = 0; i < count(); ++i) styleItem(item(i));
  m_updating = false;
}

int ThumbnailStrip::referenceRow() const {
  for (int i = 0; i < count(); ++i)
    if (!m_referencePath.isEmpty() && item(i)->data(kPathRole).toString() == m_referencePath) return i;
  return -1;
}

bool ThumbnailStrip::isIncluded(int r) const { return item(r) && item(r)->checkState() == Qt::Checked; }

QStringList ThumbnailStrip::order() const {
  QStringList paths;
  for (int i = 0; i < count(); ++i) paths << item(i)->data(kPathRole).toString();
  return paths;
}

void ThumbnailStrip::dropEvent(QDropEvent* e) {
  // Our own reordering instead of the view's (icon mode would only move the icon's position).
  if (e->source() != this) {
    e->ignore();
    return;
  }
  const int from = currentRow();
  QListWidgetItem* target = itemAt(e->position().toPoint());
  int to = target ? row(target) : count() - 1;
  if (target && e->position().x() > visualItemRect(target).center().x() && to < from) ++to;
  if (target && e->position().x() < visualItemRect(target).center().x() && to > from) --to;
  e->setDropAction(Qt::CopyAction);  // not Move: the view must not delete the dragged item
  e->accept();
  moveSlice(from, to);
}

void ThumbnailStrip::onContextMenu(const QPoint& pos) {
  QListWidgetItem* it = itemAt(pos);
  if (!it) return;
  const int r = row(it);
  QMenu menu(this);
  if (isIncluded(r)) {
    menu.addAction(tr("Exclude from the stack"), this, [this, r] { setIncluded(r, false); });
  } else {
    menu.addAction(tr("Include in the stack"), this, [this, r] { setIncluded(r, true); });
  }
  QAction* ref = menu.addAction(tr("Use as Reference Slice"), this, [this, r] { Q_EMIT referenceRequested(r); });
  ref->setEnabled(isIncluded(r) && r != referenceRow());
  menu.addAction(tr("Move left"), this, [this, r] { moveSlice(r, r - 1); });
  menu.addAction(tr("Move right"), this, [this, r] { moveSlice(r, r + 1); });
  menu.exec(viewport()->mapToGlobal(pos));
}

}  // namespace wsi::ui
