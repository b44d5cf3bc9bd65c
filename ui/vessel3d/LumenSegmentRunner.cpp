#include "ui/vessel3d/LumenSegmentRunner.h"

#include <QtConcurrent/QtConcurrentRun>

#include "core/common/Progress.h"
#include "core/lumen/LumenSegmenter.h"
#include "core/lumen/RoiFrame.h"
#include "ui/register/QtProgressSink.h"

namespace wsi::ui {

std::shared_ptr<const LumenSegmentResult> segmentAllRois(const StackRegistration& registration, Progress& progress) {
  auto out = std::make_shared<LumenSegmentResult>();
  try {
    for (size_t roi = 0; roi < registration.rois.size(); ++roi) {
      const RoiFrame frame = roiFrame(registration, static_cast<int>(roi), 0);  // automatic mask size
      out->masks.push_back(segmentLumen(frame, LumenParams{}, progress));
    }
  } catch (const Cancelled&) {
    out->cancelled = true;
  } catch (const std::exception& e) {
    out->error = e.what();
  } catch (...) {
    out->error = "unknown error";
  }
  return out;
}

LumenSegmentRunner::LumenSegmentRunner(QObject* parent) : QObject(parent), m_sink(new QtProgressSink(100, this)) {
  connect(m_sink, &QtProgressSink::progress, this, &LumenSegmentRunner::progress);
  connect(&m_watcher, &QFutureWatcher<std::shared_ptr<const LumenSegmentResult>>::finished, this,
          &LumenSegmentRunner::onFinished);
}

LumenSegmentRunner::~LumenSegmentRunner() {
  if (m_running) {
    m_cancel->cancel();
    m_watcher.waitForFinished();
  }
}

void LumenSegmentRunner::start(std::shared_ptr<const StackRegistration> registration) {
  if (m_running || !registration) return;
  m_cancel = std::make_shared<CancelToken>();
  m_sink->reset();
  m_running = true;
  m_watcher.setFuture(QtConcurrent::run([registration, cancel = m_cancel, sink = m_sink] {
    Progress p(sink, cancel.get());
    return segmentAllRois(*registration, p);
  }));
}

void LumenSegmentRunner::cancel() {
  if (m_running) m_cancel->cancel();
}

void LumenSegmentRunner::onFinished() {
  m_running = false;
  Q_EMIT finished(m_watcher.result());
}

}  // namespace wsi::ui
