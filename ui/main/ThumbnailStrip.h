#pragma once
// The stack's thumbnail strip: one item per slice (thumbnail, name, include checkbox) in stack
// order. Drag an item to reorder, untick or use the context menu to exclude. Thumbnails are read
// in the strip's own thread pool (which also opens each slide, so later accesses are cached).
#include <QListWidget>
#include <QThreadPool>

#include "core/io/Stack.h"

namespace wsi::ui {

class ThumbnailStrip : public QListWidget {
  Q_OBJECT
 public:
  static constexpr int kThumbSide = 128;

  explicit ThumbnailStrip(QWidget* parent = nullptr);
  ~ThumbnailStrip() override;

  // Fills the strip from `stack` (paths identify the slices); loads the thumbnails.
  void setStack(const Stack& stack);
  // Puts the items in `stack`'s order with its exclusions, without reloading anything and without
  // reporting (after a change the session made or refused).
  void syncTo(const Stack& stack);
  // Moves item `from` to position `to` and reports the new order (as a drag does).
  void moveSlice(int from, int to);
  void setIncluded(int row, bool included);
  bool isIncluded(int row) const;
  QStringList order() const;  // paths, strip order
  // Marks the reference slice (a blue frame, a bold name); -1 for none.
  void setReferenceRow(int row);
  int referenceRow() const;
  int thumbnailsLoaded() const { return m_loaded; }

 Q_SIGNALS:
  void orderChanged(QStringList paths);
  void inclusionChanged(int row, bool included);
  void sliceActivated(int row);
  void referenceRequested(int row);                                 // "Use as Reference Slice" in the context menu
  void sliceUnreadable(const QString& path, const QString& error);  // its thumbnail could not be read

 protected:
  void dropEvent(QDropEvent* e) override;

 private:
  void onThumbnail(const QString& path, const QImage& image, const QString& error);
  void onContextMenu(const QPoint& pos);
  void styleItem(QListWidgetItem* item);

  QThreadPool m_pool;
  int m_generation = 0;
  int m_loaded = 0;
  bool m_updating = false;
  QString m_referencePath;
};

}  // namespace wsi::ui
