#include "ui/check/MaskEditor.h"

#include <QUndoCommand>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wsi::ui {
namespace {

class StrokeCommand : public QUndoCommand {
 public:
  StrokeCommand(MaskEditor& editor, int roi, int section, cv::Mat before, cv::Mat after, bool erase)
      : m_editor(editor), m_roi(roi), m_section(section), m_before(std::move(before)), m_after(std::move(after)) {
    setText(erase ? MaskEditor::tr("Erase lumen") : MaskEditor::tr("Paint lumen"));
  }
  void undo() override { m_editor.replaceSection(m_roi, m_section, m_before); }
  void redo() override {
    if (m_first) m_first = false;  // the stroke is already on the mask
    else m_editor.replaceSection(m_roi, m_section, m_after);
  }

 private:
  MaskEditor& m_editor;
  int m_roi, m_section;
  cv::Mat m_before, m_after;  // never written to again
  bool m_first = true;
};

}  // namespace

MaskEditor::MaskEditor(QObject* parent) : QObject(parent) {
  m_undo.setUndoLimit(64);
  m_commit.setSingleShot(true);
  m_commit.setInterval(300);
  connect(&m_commit, &QTimer::timeout, this, &MaskEditor::commitNow);
}

void MaskEditor::setMasks(std::vector<RegisteredMasks> masks) {
  if (stroking()) endStroke();
  m_commit.stop();
  m_undo.clear();
  m_masks = std::move(masks);
  Q_EMIT masksReset();
}

int MaskEditor::roiIndex(const RoiSpec& roi) const {
  for (size_t i = 0; i < m_masks.size(); ++i)
    if (m_masks[i].roiName == roi.name) return static_cast<int>(i);
  for (size_t i = 0; i < m_masks.size(); ++i)
    if (m_masks[i].box0 == roi.box0) return static_cast<int>(i);
  return -1;
}

const RegisteredMasks* MaskEditor::masksFor(const RoiSpec& roi) const {
  const int i = roiIndex(roi);
  return i < 0 ? nullptr : &m_masks[static_cast<size_t>(i)];
}

cv::Mat MaskEditor::mask(const RoiSpec& roi, int section) const {
  const RegisteredMasks* m = masksFor(roi);
  if (!m || section < 0 || static_cast<size_t>(section) >= m->sections.size()) return {};
  return m->sections[static_cast<size_t>(section)];
}

int MaskEditor::ensureRoi(const RoiSpec& roi, int sections, double downsample, double mppX, double mppY) {
  int i = roiIndex(roi);
  if (i < 0) {
    RegisteredMasks m;
    m.roiName = roi.name;
    m.box0 = roi.box0;
    m.downsample = downsample;
    m.mppX = mppX;
    m.mppY = mppY;
    m_masks.push_back(std::move(m));
    i = static_cast<int>(m_masks.size()) - 1;
  }
  auto& secs = m_masks[static_cast<size_t>(i)].sections;
  if (secs.size() < static_cast<size_t>(sections)) secs.resize(static_cast<size_t>(sections));
  return i;
}

void MaskEditor::beginStroke(const RoiSpec& roi, int sections, int section, double downsample, double mppX,
                             double mppY) {
  if (stroking()) endStroke();
  if (section < 0 || section >= sections) return;
  m_commit.stop();  // the write-back waits for the end of this stroke
  m_strokeRoi = ensureRoi(roi, sections, downsample, mppX, mppY);
  m_strokeSection = section;
  RegisteredMasks& m = m_masks[static_cast<size_t>(m_strokeRoi)];
  m_before = m.sections[static_cast<size_t>(section)];
  m_work = m_before.empty() ? cv::Mat(m.maskSize(), CV_8UC1, cv::Scalar(0)) : m_before.clone();
  m.sections[static_cast<size_t>(section)] = m_work;
  m_hasLast = false;
}

void MaskEditor::dab(cv::Point2d point0, double radius0, bool erase) {
  if (!stroking()) return;
  const RegisteredMasks& m = m_masks[static_cast<size_t>(m_strokeRoi)];
  const cv::Point2d p((point0.x - m.box0.x) / m.downsample, (point0.y - m.box0.y) / m.downsample);
  const int r = std::max(1, int(std::lround(radius0 / m.downsample)));
  const cv::Scalar value(erase ? 0 : 255);
  const cv::Point c(int(std::lround(p.x)), int(std::lround(p.y)));
  if (m_hasLast)
    cv::line(m_work, cv::Point(int(std::lround(m_last.x)), int(std::lround(m_last.y))), c, value, 2 * r, cv::LINE_8);
  cv::circle(m_work, c, r, value, cv::FILLED, cv::LINE_8);
  m_last = p;
  m_hasLast = true;
  m_erasing = erase;
  Q_EMIT sectionEdited(QString::fromStdString(m.roiName), m_strokeSection);
}

void MaskEditor::endStroke() {
  if (!stroking()) return;
  const int roi = m_strokeRoi, section = m_strokeSection;
  m_strokeRoi = m_strokeSection = -1;
  if (m_hasLast) m_undo.push(new StrokeCommand(*this, roi, section, m_before, m_work, m_erasing));
  else m_masks[static_cast<size_t>(roi)].sections[static_cast<size_t>(section)] = m_before;  // nothing painted
  m_before.release();
  m_work.release();
  m_hasLast = false;
  Q_EMIT sectionEdited(QString::fromStdString(m_masks[static_cast<size_t>(roi)].roiName), section);
  m_commit.start();
}

void MaskEditor::replaceSection(int roiIndex, int section, const cv::Mat& mask) {
  if (roiIndex < 0 || static_cast<size_t>(roiIndex) >= m_masks.size()) return;
  auto& secs = m_masks[static_cast<size_t>(roiIndex)].sections;
  if (section < 0 || static_cast<size_t>(section) >= secs.size()) return;
  secs[static_cast<size_t>(section)] = mask;
  Q_EMIT sectionEdited(QString::fromStdString(m_masks[static_cast<size_t>(roiIndex)].roiName), section);
  m_commit.start();
}

void MaskEditor::commitNow() {
  m_commit.stop();
  if (m_sink) m_sink(m_masks);
}

}  // namespace wsi::ui
