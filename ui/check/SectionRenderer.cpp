#include "ui/check/SectionRenderer.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <mutex>

#include "core/field/FieldRender.h"
#include "core/io/SlideFactory.h"
#include "core/register/WarpedRegion.h"

namespace wsi::ui {

// Slides opened once per path, shared by the workers (reads are thread-safe).
class SlidePool {
 public:
  SlidePtr open(const std::string& path) {
    {
      std::lock_guard lock(m_mutex);
      if (auto it = m_slides.find(path); it != m_slides.end()) return it->second;
    }
    SlidePtr slide = openSlide(path);  // outside the lock: IO
    std::lock_guard lock(m_mutex);
    return m_slides.emplace(path, std::move(slide)).first->second;
  }
  SlidePtr find(const std::string& path) const {
    std::lock_guard lock(m_mutex);
    auto it = m_slides.find(path);
    return it == m_slides.end() ? nullptr : it->second;
  }

 private:
  mutable std::mutex m_mutex;
  std::map<std::string, SlidePtr> m_slides;
};

namespace {

QImage toQImage(const cv::Mat& rgb) {
  const QImage wrapped(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step), QImage::Format_RGB888);
  return wrapped.convertToFormat(QImage::Format_RGB32);  // a deep copy, fast to draw
}

RenderedSection renderSection(const std::shared_ptr<const CheckFrame>& frame, const std::shared_ptr<SlidePool>& pool,
                              int section) {
  RenderedSection out;
  QElapsedTimer clock;
  clock.start();
  try {
    const size_t s = static_cast<size_t>(section);
    const SlidePtr slide = pool->open(frame->files.at(s));
    const SectionField* field = s < frame->fields.size() ? frame->fields[s].get() : nullptr;
    const cv::Mat rgb = field && !field->pulls().empty()
                            ? renderThroughField(*slide, *field, frame->downsample, frame->rect0)
                            : renderWarped(*slide, frame->toRef.at(s), frame->downsample, frame->rect0);
    out.image = std::make_shared<const QImage>(toQImage(rgb));
  } catch (const std::exception& e) {
    out.error = QString::fromLocal8Bit(e.what());
  } catch (...) {
    out.error = SectionRenderer::tr("unknown error");
  }
  out.milliseconds = double(clock.nsecsElapsed()) / 1e6;
  return out;
}

qint64 bytesOf(const RenderedSection& r) { return r.image ? r.image->sizeInBytes() : 0; }

}  // namespace

SectionRenderer::SectionRenderer(QObject* parent) : QObject(parent), m_slides(std::make_shared<SlidePool>()) {
  m_pool.setMaxThreadCount(2);
}

SectionRenderer::~SectionRenderer() { m_pool.waitForDone(); }

void SectionRenderer::setFrame(std::shared_ptr<const CheckFrame> frame) {
  if (m_frame && frame && m_frame->files != frame->files) m_slides = std::make_shared<SlidePool>();
  m_frame = std::move(frame);
  ++m_generation;
  m_queue.clear();
  m_running.clear();
  m_cache.clear();
  m_lru.clear();
}

void SectionRenderer::request(const std::vector<int>& sections) {
  m_queue.clear();
  if (!m_frame) return;
  for (int s : sections) {
    if (s < 0 || s >= m_frame->sections() || m_cache.count(s) || m_running.count(s)) continue;
    if (std::find(m_queue.begin(), m_queue.end(), s) == m_queue.end()) m_queue.push_back(s);
  }
  for (int s : sections) {  // what is wanted again counts as recently used
    if (!m_cache.count(s)) continue;
    m_lru.remove(s);
    m_lru.push_front(s);
  }
  startJobs();
}

RenderedSection SectionRenderer::result(int section) const {
  auto it = m_cache.find(section);
  return it == m_cache.end() ? RenderedSection{} : it->second;
}

double SectionRenderer::mppX(const std::string& path) const {
  const SlidePtr s = m_slides->find(path);
  return s && s->mppX() ? *s->mppX() : 0.0;
}

double SectionRenderer::mppY(const std::string& path) const {
  const SlidePtr s = m_slides->find(path);
  return s && s->mppY() ? *s->mppY() : 0.0;
}

void SectionRenderer::startJobs() {
  while (m_inFlight < m_pool.maxThreadCount() && !m_queue.empty()) {
    const int section = m_queue.front();
    m_queue.pop_front();
    m_running.insert(section);
    ++m_inFlight;
    auto* watcher = new QFutureWatcher<RenderedSection>(this);
    const int generation = m_generation;
    connect(watcher, &QFutureWatcher<RenderedSection>::finished, this, [this, watcher, generation, section] {
      --m_inFlight;
      onFinished(generation, section, watcher->result());
      watcher->deleteLater();
    });
    watcher->setFuture(QtConcurrent::run(&m_pool, renderSection, m_frame, m_slides, section));
  }
}

void SectionRenderer::onFinished(int generation, int section, const RenderedSection& result) {
  if (generation == m_generation) {
    m_running.erase(section);
    m_lastMs = result.milliseconds;
    insert(section, result);
  }
  startJobs();
  if (generation == m_generation) Q_EMIT sectionReady(section);
}

void SectionRenderer::insert(int section, const RenderedSection& result) {
  m_cache[section] = result;
  m_lru.remove(section);
  m_lru.push_front(section);
  qint64 total = 0;
  for (const auto& [s, r] : m_cache) total += bytesOf(r);
  // Keep at least the three most recent (the pair on screen and the next one).
  while (total > m_cacheBytes && m_lru.size() > 3) {
    const int old = m_lru.back();
    m_lru.pop_back();
    total -= bytesOf(m_cache[old]);
    m_cache.erase(old);
  }
}

}  // namespace wsi::ui
