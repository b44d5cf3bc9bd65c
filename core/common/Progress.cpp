#include "core/common/Progress.h"

#include <chrono>
#include <cstdio>

namespace wsi {

void ConsoleProgress::report(ProgressStage stage, int done, int total, const std::string& detail) {
  if (m_quiet) return;
  const std::lock_guard lock(m_mutex);
  using Clock = std::chrono::steady_clock;
  const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  const bool boundary = !m_any || stage != m_lastStage || done == total || done == 0;
  if (!boundary && now - m_lastTime < 0.5) return;  // throttle to two lines a second
  m_any = true;
  m_lastStage = stage;
  m_lastTime = now;
  std::fprintf(stderr, "[%s] %d/%d %s\n", toString(stage), done, total, detail.c_str());
}

}  // namespace wsi
