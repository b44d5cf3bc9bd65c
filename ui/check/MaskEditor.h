#pragma once
// The lumen masks as the alignment check edits them: brush and eraser strokes on one section's
// mask of one ROI, each stroke one undo step of a private QUndoStack, written back through a sink
// (Session::setEditedMasks) shortly after the stroke ends. A mask is never changed in place once
// handed out: a stroke paints into a fresh copy, so readers in other threads keep a stable image.
#include <QObject>
#include <QTimer>
#include <QUndoStack>
#include <functional>
#include <vector>

#include "core/lumen/RegisteredMasks.h"
#include "core/register/StackRegistrar.h"

namespace wsi::ui {

class MaskEditor : public QObject {
  Q_OBJECT
 public:
  using Sink = std::function<void(const std::vector<RegisteredMasks>&)>;
  explicit MaskEditor(QObject* parent = nullptr);

  // Masks from elsewhere (segmentation, import, a new registration): replaces everything, clears
  // the undo history and any pending write-back.
  void setMasks(std::vector<RegisteredMasks> masks);
  const std::vector<RegisteredMasks>& masks() const { return m_masks; }
  // The masks of `roi` (matched by name, else by box), null when none.
  const RegisteredMasks* masksFor(const RoiSpec& roi) const;
  // Section `section` of `roi`'s masks; an empty Mat when there is none.
  cv::Mat mask(const RoiSpec& roi, int section) const;

  // A stroke on `section` of `roi` (a stack of `sections`). Without masks for the ROI, empty masks
  // of maskSize() at `downsample` are made. Points and radii are reference level-0 px.
  void beginStroke(const RoiSpec& roi, int sections, int section, double downsample, double mppX, double mppY);
  void dab(cv::Point2d point0, double radius0, bool erase);
  void endStroke();
  bool stroking() const { return m_strokeRoi >= 0; }

  QUndoStack* undoStack() { return &m_undo; }
  void setSink(Sink sink) { m_sink = std::move(sink); }
  void setCommitDelay(int ms) { m_commit.setInterval(ms); }
  bool commitPending() const { return m_commit.isActive(); }
  void commitNow();

  // Used by the undo commands.
  void replaceSection(int roiIndex, int section, const cv::Mat& mask);

 Q_SIGNALS:
  void sectionEdited(const QString& roiName, int section);  // a dab, an undo or a redo
  void masksReset();                                        // setMasks

 private:
  int roiIndex(const RoiSpec& roi) const;
  int ensureRoi(const RoiSpec& roi, int sections, double downsample, double mppX, double mppY);

  std::vector<RegisteredMasks> m_masks;
  QUndoStack m_undo;
  QTimer m_commit;
  Sink m_sink;
  int m_strokeRoi = -1, m_strokeSection = -1;
  cv::Mat m_before, m_work;
  cv::Point2d m_last;
  bool m_hasLast = false;
  bool m_erasing = false;
};

}  // namespace wsi::ui
