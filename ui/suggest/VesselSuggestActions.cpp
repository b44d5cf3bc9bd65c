#include "ui/suggest/VesselSuggestActions.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include "core/io/SlideFactory.h"
#include "ui/common/CoreJob.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/roi/RoiModel.h"
#include "ui/suggest/SuggestSettingsDialog.h"
#include "ui/suggest/SuggestionOverlay.h"
#include "ui/view/SlideView.h"

namespace wsi::ui {

namespace {
constexpr int kNoticeMs = 8000;
}

VesselSuggestActions::VesselSuggestActions(MainWindow& window)
    : QObject(&window), m_window(window), m_view(window.slideView()), m_overlay(new SuggestionOverlay(this)),
      m_job(new CoreJob(QStringLiteral("suggest"), this)) {
  m_job->setCancelWins(true);
  QMenu* edit = window.actions()->editMenu;
  edit->addSeparator();
  m_suggest = edit->addAction(tr("Suggest &Vessels"), this, &VesselSuggestActions::suggest);
  m_suggest->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V));
  m_suggest->setToolTip(tr("Find candidate vessel lumens on the reference slice (Ctrl+Shift+V)"));
  m_settings = edit->addAction(tr("Suggestion Settings…"), this, &VesselSuggestActions::editSettings);
  m_settings->setToolTip(tr("What Suggest Vessels looks for: the smallest lumen, how many, the lowest score"));
  m_dismiss = edit->addAction(tr("Dismiss Suggestions"), this, &VesselSuggestActions::dismissAll);
  createStatusWidget();
  window.slideView()->addOverlay(m_overlay);
  connect(m_overlay, &SuggestionOverlay::accepted, this, &VesselSuggestActions::accept);
  connect(m_overlay, &SuggestionOverlay::dismissed, this, &VesselSuggestActions::dismiss);
  connect(m_overlay, &SuggestionOverlay::changed, window.slideView(), qOverload<>(&QWidget::update));
  connect(m_overlay, &SuggestionOverlay::changed, this, &VesselSuggestActions::updateState);
  connect(&window, &MainWindow::currentSliceChanged, this, &VesselSuggestActions::updateShown);
  connect(window.session(), &Session::stackOpened, this, [this] {
    ++m_runGeneration;
    cancel();
    m_overlay->setSuggestions({});
  });
  connect(m_job, &CoreJob::progress, this, [this](ProgressStage, int done, int total, const QString&) {
    if (total > 0) m_progress->setRange(0, total), m_progress->setValue(done);
  });
  connect(m_job, &CoreJob::failed, this,
          [this](const QString& message) { end(tr("No vessels suggested: %1").arg(message)); });
  connect(m_job, &CoreJob::cancelled, this, [this] { end(tr("Vessel suggestion cancelled.")); });
  updateState();
}

VesselSuggestActions::~VesselSuggestActions() {
  if (m_view) m_view->removeOverlay(m_overlay);
}

void VesselSuggestActions::createStatusWidget() {
  m_statusWidget = new QWidget;
  auto* l = new QHBoxLayout(m_statusWidget);
  l->setContentsMargins(0, 0, 0, 0);
  m_label = new QLabel(tr("Suggesting vessels…"));
  m_progress = new QProgressBar;
  m_progress->setMaximumWidth(120);
  m_cancel = new QPushButton(tr("Cancel"));
  m_cancel->setToolTip(tr("Stop the vessel suggestion"));
  connect(m_cancel, &QPushButton::clicked, this, &VesselSuggestActions::cancel);
  l->addWidget(m_label);
  l->addWidget(m_progress);
  l->addWidget(m_cancel);
  m_window.statusBar()->addPermanentWidget(m_statusWidget);
  m_statusWidget->hide();
}

bool VesselSuggestActions::isRunning() const { return m_job->isRunning(); }
QString VesselSuggestActions::statusText() const { return m_lastMessage; }

void VesselSuggestActions::suggest() {
  const auto stack = m_window.stack();
  const int reference = m_window.referenceSlice();
  if (isRunning() || !stack || reference < 0) return;
  if (m_window.currentSlice() != reference) m_window.setCurrentSlice(reference);  // the ROIs' slice
  m_slicePath = stack->slice(static_cast<size_t>(reference)).path();
  m_overlay->setSuggestions({});
  const int generation = ++m_runGeneration;
  // A slide of its own: the view's tile loader reads the shown one meanwhile.
  m_job->start([path = m_slicePath, params = SuggestSettingsDialog::load()](
                   Progress& p) { return suggestVessels(*openSlide(path), params, p); },
               [this, generation](const SuggestResult& r) {
                 if (generation == m_runGeneration) onResult(r);
                 else end({});
               });
  m_progress->setRange(0, 0);
  m_cancel->setEnabled(true);
  m_statusWidget->show();
  m_lastMessage = tr("Suggesting vessels…");
  updateState();
}

void VesselSuggestActions::cancel() {
  if (!isRunning()) return;
  m_job->cancel();
  m_cancel->setEnabled(false);
}

void VesselSuggestActions::onResult(const SuggestResult& result) {
  m_overlay->setSuggestions(result.suggestions);
  updateShown();
  end(result.suggestions.empty() ? tr("No vessels found on the reference slice.")
                                 : tr("%n vessel(s) suggested: ✓ makes one an ROI, ✕ dismisses it.", nullptr,
                                      static_cast<int>(result.suggestions.size())));
}

void VesselSuggestActions::end(const QString& message) {
  m_statusWidget->hide();
  if (!message.isEmpty()) {
    m_lastMessage = message;
    m_window.statusBar()->showMessage(message, kNoticeMs);
  }
  updateState();
  Q_EMIT finished();
}

bool VesselSuggestActions::accept(int index) {
  const auto& all = m_overlay->suggestions();
  if (index < 0 || index >= static_cast<int>(all.size())) return false;
  const cv::Rect& b = all[static_cast<size_t>(index)].box0;
  if (!m_window.roiModel()->addRoi(QRect(b.x, b.y, b.width, b.height))) {
    m_lastMessage = tr("The suggestion was not made an ROI (the ROIs cannot change now).");
    m_window.statusBar()->showMessage(m_lastMessage, kNoticeMs);
    return false;
  }
  m_overlay->remove(index);
  return true;
}

void VesselSuggestActions::editSettings() {
  SuggestSettingsDialog dialog(SuggestSettingsDialog::load(), &m_window);
  if (dialog.exec() == QDialog::Accepted) SuggestSettingsDialog::store(dialog.params());
}

void VesselSuggestActions::dismiss(int index) { m_overlay->remove(index); }
void VesselSuggestActions::dismissAll() { m_overlay->setSuggestions({}); }

void VesselSuggestActions::updateShown() {
  const auto stack = m_window.stack();
  const int current = m_window.currentSlice();
  m_overlay->setShown(stack && current >= 0 && stack->slice(static_cast<size_t>(current)).path() == m_slicePath);
}

void VesselSuggestActions::updateState() {
  m_suggest->setEnabled(!isRunning() && m_window.stack() != nullptr);
  m_dismiss->setEnabled(!m_overlay->suggestions().empty());
}

}  // namespace wsi::ui
