#include "ui/register/RegistrationWorker.h"

#include "ui/common/CoreJob.h"
#include "ui/results/ResultDice.h"

namespace wsi::ui {

namespace {

struct Outcome {
  std::shared_ptr<const StackRegistration> result;
  std::vector<std::vector<double>> dice;
  QString diceError;
};

}  // namespace

RegistrationWorker::RegistrationWorker(QObject* parent)
    : QObject(parent), m_job(new CoreJob(QStringLiteral("registration"), this)) {
  m_job->setCancelWins(true);  // a registration that ends after Cancel is reported as cancelled
  connect(m_job, &CoreJob::progress, this, &RegistrationWorker::progress);
  connect(m_job, &CoreJob::failed, this, &RegistrationWorker::failed);
  connect(m_job, &CoreJob::cancelled, this, &RegistrationWorker::cancelled);
}

RegistrationWorker::~RegistrationWorker() = default;  // m_job cancels and waits

bool RegistrationWorker::isRunning() const { return m_job->isRunning(); }

bool RegistrationWorker::start(std::vector<std::string> files, std::vector<RoiSpec> rois, RegistrationParams params) {
  if (m_job->isRunning()) return false;
  m_dice.clear();
  m_diceError.clear();
  auto work = [truth = m_truthDir, files = std::move(files), rois = std::move(rois),
               params = std::move(params)](Progress& progress) {
    Outcome outcome;
    outcome.result = std::make_shared<const StackRegistration>(registerStack(files, rois, params, progress));
    if (!truth.empty()) {
      const CaughtOutcome dice = runCaught([&] { outcome.dice = diceFromGroundTruth(*outcome.result, truth); });
      outcome.diceError = dice.message;
    }
    return outcome;
  };
  return m_job->start(std::move(work), [this](Outcome outcome) {
    m_dice = std::move(outcome.dice);
    m_diceError = outcome.diceError;
    Q_EMIT finished(outcome.result);
  });
}

void RegistrationWorker::cancel() { m_job->cancel(); }

}  // namespace wsi::ui
