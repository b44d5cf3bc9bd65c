#include "ui/register/RegisterPanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/register/ParamsDialog.h"
#include "ui/register/RegistrationWorker.h"
#include "ui/session/Session.h"

namespace wsi::ui {

RegisterPanel::RegisterPanel(QWidget* parent)
    : QWidget(parent), m_worker(new RegistrationWorker(this)), m_run(new QPushButton(tr("Register"))),
      m_paramsButton(new QPushButton(tr("Parameters…"))), m_cancel(new QPushButton(tr("Cancel"))),
      m_bar(new QProgressBar), m_state(new QLabel) {
  m_run->setDefault(true);
  m_run->setToolTip(tr("Register the stack around the ROIs"));
  m_bar->setTextVisible(true);
  m_bar->setRange(0, 1);
  m_bar->setValue(0);
  m_bar->setFormat(tr("Idle"));
  m_state->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_run);
  buttons->addWidget(m_paramsButton);
  buttons->addStretch(1);
  buttons->addWidget(m_cancel);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(m_bar);
  layout->addWidget(m_state);
  layout->addStretch(1);
  connect(m_run, &QPushButton::clicked, this, &RegisterPanel::run);
  connect(m_cancel, &QPushButton::clicked, this, &RegisterPanel::cancel);
  connect(m_paramsButton, &QPushButton::clicked, this, &RegisterPanel::editParams);
  connect(m_worker, &RegistrationWorker::progress, this, &RegisterPanel::onProgress);
  connect(m_worker, &RegistrationWorker::finished, this, [this](std::shared_ptr<const StackRegistration> result) {
    setRunning(false);
    m_bar->setRange(0, 1);
    m_bar->setValue(1);
    m_bar->setFormat(tr("Done"));
    m_state->setText(m_worker->lastDiceError().isEmpty() ? QString()
                                                         : tr("Dice not computed: %1").arg(m_worker->lastDiceError()));
    Q_EMIT resultReady(std::move(result), m_worker->lastDice());
  });
  connect(m_worker, &RegistrationWorker::cancelled, this, [this] {
    setRunning(false);
    m_bar->setRange(0, 1);
    m_bar->setValue(0);
    m_bar->setFormat(tr("Cancelled"));
  });
  connect(m_worker, &RegistrationWorker::failed, this, &RegisterPanel::onFailed);
  setRunning(false);
}

void RegisterPanel::setGroundTruthDir(const QString& dir) { m_worker->setGroundTruthDir(dir); }

void RegisterPanel::setSession(Session* session) {
  m_session = session;
  if (m_session)
    connect(m_session, &Session::paramsChanged, this, [this] {
      showNotes(params());
      Q_EMIT paramsChanged(params());
    });
}

// Settings that the others make ineffective (RegistrationParams::notes), shown on the state line
// whenever the parameters change (a run's progress then takes the line); a note no longer true is
// taken away.
void RegisterPanel::showNotes(const RegistrationParams& params) {
  QStringList notes;
  for (const std::string& n : params.notes()) notes << QString::fromStdString(n);
  const QString text = notes.isEmpty() ? QString() : tr("Note: %1").arg(notes.join(QStringLiteral("\n")));
  if (!text.isEmpty()) m_state->setText(text);
  else if (!m_note.isEmpty() && m_state->text() == m_note) m_state->clear();  // only our own note
  m_note = text;
}

QString RegisterPanel::stateText() const { return m_state->text(); }

const RegistrationParams& RegisterPanel::params() const { return m_session ? m_session->params() : m_params; }

void RegisterPanel::setParams(const RegistrationParams& params) {
  if (m_session) {
    m_session->setParams(params);  // its paramsChanged shows the notes of those it kept
  } else {
    m_params = params;
    showNotes(m_params);
  }
}

void RegisterPanel::run() {
  if (m_worker->isRunning()) return;
  RunInputs in;
  if (m_session) {
    in = m_session->currentInputs();
  } else if (m_provider) {
    const RegistrationInput given = m_provider();
    in = RunInputs{given.files, given.rois, given.reference, m_params};
    in.params.reference = given.reference;
  }
  if (in.files.empty()) return hint(tr("Open a stack first."));
  if (in.rois.empty()) return hint(tr("Draw an ROI on the reference slice first (ROI tool, R)."));
  *m_runInputs = in;
  if (!m_worker->start(in.files, in.rois, in.params)) return;
  m_state->clear();
  m_note.clear();
  m_slice.clear();
  m_bar->setRange(0, 0);  // busy until the first report
  m_bar->setFormat(tr("Starting…"));
  setRunning(true);
}

void RegisterPanel::cancel() {
  if (!m_worker->isRunning()) return;
  m_worker->cancel();
  m_bar->setFormat(tr("Cancelling…"));
  m_cancel->setEnabled(false);
}

void RegisterPanel::editParams() {
  ParamsDialog dialog(params(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  setParams(dialog.params());
  if (!m_session) Q_EMIT paramsChanged(m_params);  // the session's signal says it otherwise
}

namespace {

// Core's stages, translated for display; other stages are shown by their name.
QString stageLabel(ProgressStage stage) {
  if (stage == ProgressStage::Register) return RegisterPanel::tr("Registering");
  if (stage == ProgressStage::FineRegistration) return RegisterPanel::tr("Fine registration");
  return QString::fromLatin1(toString(stage));
}

}  // namespace

void RegisterPanel::onProgress(ProgressStage stage, int done, int total, const QString& detail) {
  if (!m_worker->isRunning()) return;  // a late report of a finished run
  // The bar follows the pair loop (stage Register, detail "slice i of n"); inner stages only
  // change the text, which keeps the slice.
  QString text;
  if (stage == ProgressStage::Register) {
    m_bar->setRange(0, std::max(1, total));
    m_bar->setValue(std::clamp(done, 0, std::max(1, total)));
    m_slice = detail;
    text = detail.isEmpty() ? stageLabel(stage) : tr("%1 — %2").arg(stageLabel(stage), detail);
  } else {
    const QString units = total > 0 ? tr("%1 of %2").arg(done).arg(total) : QString();
    text = m_slice.isEmpty() ? tr("%1 %2").arg(stageLabel(stage), units)
                             : tr("%1 — %2 (%3)").arg(stageLabel(stage), m_slice, units);
  }
  m_bar->setFormat(text);
  m_state->setText(text);
}

void RegisterPanel::setRunning(bool running) {
  m_run->setEnabled(!running);
  m_paramsButton->setEnabled(!running);
  m_cancel->setEnabled(running);
  if (m_session) m_session->setWorkRunning(Work::Registration, running, [this] { cancel(); });
  Q_EMIT runningChanged(running);
}

void RegisterPanel::hint(const QString& message) {
  m_state->setText(message);
  Q_EMIT failed(message);
  if (!m_quiet) QMessageBox::information(this, tr("Register"), message);
}

void RegisterPanel::onFailed(const QString& message) {
  setRunning(false);
  m_bar->setRange(0, 1);
  m_bar->setValue(0);
  m_bar->setFormat(tr("Failed"));
  m_state->setText(message);
  Q_EMIT failed(message);
  if (!m_quiet) QMessageBox::warning(this, tr("Registration failed"), message);
}

}  // namespace wsi::ui
