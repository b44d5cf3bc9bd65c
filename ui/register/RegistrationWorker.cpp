#include "ui/register/RegistrationWorker.h"

#include <QThread>

#include "ui/register/QtProgressSink.h"
#include "ui/results/ResultDice.h"

namespace wsi::ui {

struct RegistrationWorker::Outcome {
  std::shared_ptr<const StackRegistration> result;
  std::vector<std::vector<double>> dice;
  QString error, diceError;
  bool cancelled = false;
};

RegistrationWorker::RegistrationWorker(QObject* parent) : QObject(parent), m_sink(new QtProgressSink(100, this)) {
  connect(m_sink, &QtProgressSink::progress, this, &RegistrationWorker::progress);
}

RegistrationWorker::~RegistrationWorker() {
  if (!m_thread) return;
  m_cancel->cancel();
  m_thread->wait();  // the queued delivery to this object is dropped with it
  delete m_thread;
}

bool RegistrationWorker::start(std::vector<std::string> files, std::vector<RoiSpec> rois, RegistrationParams params) {
  if (m_thread) return false;
  m_cancel = std::make_shared<CancelToken>();
  m_sink->reset();
  m_dice.clear();
  m_diceError.clear();
  auto job = [this, cancel = m_cancel, sink = m_sink, truth = m_truthDir, files = std::move(files),
              rois = std::move(rois), params = std::move(params)]() {
    auto outcome = std::make_shared<Outcome>();
    try {
      Progress progress(sink, cancel.get());
      auto reg = std::make_shared<const StackRegistration>(registerStack(files, rois, params, progress));
      outcome->result = reg;
      if (!truth.empty()) {
        try {
          outcome->dice = diceFromGroundTruth(*reg, truth);
        } catch (const std::exception& e) {
          outcome->diceError = QString::fromStdString(e.what());
        }
      }
    } catch (const Cancelled&) {
      outcome->cancelled = true;
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    } catch (...) {
      outcome->error = tr("unknown error");
    }
    QMetaObject::invokeMethod(this, [this, outcome] { deliver(outcome); }, Qt::QueuedConnection);
  };
  m_thread = QThread::create(std::move(job));
  m_thread->setObjectName(QStringLiteral("registration"));
  m_thread->start();
  return true;
}

void RegistrationWorker::cancel() {
  if (m_cancel) m_cancel->cancel();
}

void RegistrationWorker::deliver(const std::shared_ptr<Outcome>& outcome) {
  m_thread->wait();  // the job has returned; this only joins
  delete m_thread;
  m_thread = nullptr;
  const bool userCancelled = m_cancel->cancelled();
  if (outcome->cancelled || (userCancelled && outcome->error.isEmpty())) {
    emit cancelled();
  } else if (!outcome->error.isEmpty()) {
    emit failed(outcome->error);
  } else {
    m_dice = outcome->dice;
    m_diceError = outcome->diceError;
    emit finished(outcome->result);
  }
}

}  // namespace wsi::ui
