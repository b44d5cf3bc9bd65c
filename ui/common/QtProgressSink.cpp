#include "ui/common/QtProgressSink.h"

namespace wsi::ui {

QtProgressSink::QtProgressSink(int minIntervalMs, QObject* parent) : QObject(parent), m_interval(minIntervalMs) {}

void QtProgressSink::reset() {
  const std::lock_guard lock(m_mutex);
  m_any = false;
}

void QtProgressSink::report(ProgressStage stage, int done, int total, const std::string& detail) {
  const std::lock_guard lock(m_mutex);
  const auto now = std::chrono::steady_clock::now();
  const bool pass = !m_any || stage != m_lastStage || done >= total || now - m_last >= m_interval;
  if (!pass) return;
  m_any = true;
  m_last = now;
  m_lastStage = stage;
  Q_EMIT progress(stage, done, total, QString::fromStdString(detail));
}

}  // namespace wsi::ui
