#include "ui/main/SliceOpener.h"

#include <exception>

#include "ui/common/CoreJob.h"

namespace wsi::ui {

SliceOpener::SliceOpener(QObject* parent) : QObject(parent) { m_pool.setMaxThreadCount(1); }

SliceOpener::~SliceOpener() {
  m_pool.clear();
  m_pool.waitForDone();
}

void SliceOpener::open(const Slice& slice, Done done) {
  m_pool.start([this, slice, done = std::move(done)] {
    SlidePtr slide;
    QString error;
    try {
      slide = slice.source();
    } catch (const std::exception& e) {
      error = errorReason(e);  // the callers name the file
    } catch (...) {
      error = tr("unknown error opening %1").arg(QString::fromStdString(slice.path()));
    }
    QMetaObject::invokeMethod(
        this, [done, slide, error] { done(slide, error); }, Qt::QueuedConnection);
  });
}

}  // namespace wsi::ui
