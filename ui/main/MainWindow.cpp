#include "ui/main/MainWindow.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "ui/common/RecentList.h"
#include "ui/main/LaunchOptions.h"
#include "ui/main/MainActions.h"
#include "ui/main/RegisteredSections.h"
#include "ui/main/SliceOpener.h"
#include "ui/main/StatusLabels.h"
#include "ui/main/ThumbnailStrip.h"
#include "ui/roi/RoiListWidget.h"
#include "ui/roi/RoiModel.h"
#include "ui/roi/RoiTool.h"
#include "ui/view/SlideView.h"

// Resources of a static library must be registered explicitly (outside any namespace).
static void initResources() { Q_INIT_RESOURCE(wsistack); }

namespace wsi::ui {
namespace {
const QString kRecentStacksKey = QStringLiteral("recentStacks");
constexpr int kNoticeMs = 10000;
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_session(new Session(this)) {
  initResources();
  setWindowTitle(tr("WSIStack") + QStringLiteral("[*]"));
  setWindowIcon(QIcon(QStringLiteral(":/wsistack/wsistack.svg")));
  setAcceptDrops(true);
  m_session->setAskStop([this](const QString& question) {
    return QMessageBox::question(this, tr("Work is running"), question) == QMessageBox::Yes;
  });
  m_view = new SlideView(this);
  m_roiTool = new RoiTool(roiModel(), m_view, this);
  m_view->setOverlay(m_roiTool);
  m_opener = new SliceOpener(this);
  m_registered = std::make_unique<RegisteredSections>();
  setCentralWidget(m_view);
  m_actions = new MainActions(this);
  createDocks();
  m_status = new StatusLabels(*m_view, *statusBar(), this);
  connectSession();
  connect(m_view, &SlideView::tileError, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Cannot read tiles: %1").arg(message), kNoticeMs);
  });
  connect(m_strip, &ThumbnailStrip::sliceActivated, this, &MainWindow::setCurrentSlice);
  connect(m_strip, &ThumbnailStrip::orderChanged, this, [this](const QStringList& paths) {
    if (!m_session->setOrder(paths) && stack()) m_strip->syncTo(*stack());  // refused: the strip shows the stack again
  });
  connect(m_strip, &ThumbnailStrip::inclusionChanged, this, [this](int row, bool included) {
    if (!m_session->setIncluded(row, included) && stack()) m_strip->syncTo(*stack());
  });
  connect(m_strip, &ThumbnailStrip::referenceRequested, m_session, &Session::setReferenceSlice);
  connect(m_strip, &ThumbnailStrip::sliceUnreadable, this, [this](const QString& path, const QString& error) {
    m_session->excludeUnreadable(path.toStdString(), error);
  });
  restoreSettings();
  updateStatus();
}

MainWindow::~MainWindow() = default;

void MainWindow::connectSession() {
  connect(m_session, &Session::stackOpened, this, &MainWindow::onStackOpened);
  connect(m_session, &Session::stackChanged, this, &MainWindow::onStackChanged);
  connect(m_session, &Session::modifiedChanged, this, &QWidget::setWindowModified);
  connect(m_session, &Session::resultChanged, this, &MainWindow::onResultChanged);
  connect(m_session, &Session::staleChanged, this, &MainWindow::onResultChanged);
  connect(m_session, &Session::notice, this,
          [this](const QString& text) { statusBar()->showMessage(text, kNoticeMs); });
  connect(roiModel(), &RoiModel::rejected, this,
          [this](const QString& why) { statusBar()->showMessage(why, kNoticeMs); });
}

void MainWindow::createDocks() {
  m_strip = new ThumbnailStrip(this);
  auto* stripDock = new QDockWidget(tr("Slices"), this);
  stripDock->setObjectName(QStringLiteral("slicesDock"));
  stripDock->setWidget(m_strip);
  addDockWidget(Qt::BottomDockWidgetArea, stripDock);

  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(new QLabel(tr("ROIs (level-0 px of the reference slice)"), panel));
  m_roiList = new RoiListWidget(roiModel(), panel);
  layout->addWidget(m_roiList);
  m_roiDock = new QDockWidget(tr("ROIs"), this);
  m_roiDock->setObjectName(QStringLiteral("roiDock"));
  m_roiDock->setWidget(panel);
  addDockWidget(Qt::RightDockWidgetArea, m_roiDock);
  m_actions->viewMenu->addAction(stripDock->toggleViewAction());
  m_actions->viewMenu->addAction(m_roiDock->toggleViewAction());
}

QDockWidget* MainWindow::addDock(QWidget* widget, const QString& title) {
  auto* dock = new QDockWidget(title, this);
  // A fixed name (not the translated title) so that the saved layout survives a language change.
  dock->setObjectName(QStringLiteral("dock_") + QString::fromLatin1(widget->metaObject()->className()));
  dock->setWidget(widget);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  tabifyDockWidget(m_roiDock, dock);
  m_roiDock->raise();  // the first tab shown is the ROI list, not the last dock added
  m_actions->viewMenu->addAction(dock->toggleViewAction());
  return dock;
}

bool MainWindow::openPaths(const QStringList& paths) {
  if (paths.isEmpty()) return false;
  std::shared_ptr<Stack> stack;
  try {
    if (paths.size() == 1 && QFileInfo(paths.front()).isDir()) {
      stack = std::make_shared<Stack>(Stack::openFolder(paths.front().toStdString()));
    } else {
      std::vector<std::string> files;
      for (const QString& p : paths) files.push_back(p.toStdString());
      stack = std::make_shared<Stack>(Stack::openFiles(files));
    }
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot open the stack"), QString::fromStdString(e.what()));
    return false;
  }
  if (!m_session->openStack(stack)) return false;
  setWindowTitle(tr("WSIStack — %1").arg(QFileInfo(paths.front()).fileName()) + QStringLiteral("[*]"));
  addRecent(paths);
  return true;
}

void MainWindow::onStackOpened() {
  m_view->setSlide(nullptr);  // until the new stack's first slice is open
  m_view->clearTiles();       // the old stack's tiles: never shown again, memory back
  m_referenceShown.clear();
  m_currentPath.clear();
  m_current = -1;
  if (stack()) m_strip->setStack(*stack());
  else m_strip->clear();
}

void MainWindow::onStackChanged() {
  const auto s = stack();
  if (!s) return updateStatus();
  m_strip->syncTo(*s);
  m_strip->setReferenceRow(referenceSlice());
  updateReference();
  int current = -1;
  for (size_t i = 0; i < s->size(); ++i)
    if (s->slice(i).path() == m_currentPath) current = static_cast<int>(i);
  if (current < 0) {
    setCurrentSlice(referenceSlice() >= 0 ? referenceSlice() : 0);
  } else {
    m_current = current;
    m_strip->setCurrentRow(current);
  }
  updateStatus();
}

void MainWindow::setRois(const std::vector<RoiItem>& rois) { roiModel()->reset(rois); }

bool MainWindow::applyLaunchOptions(const LaunchOptions& options) {
  if (!options.error.isEmpty()) {
    QMessageBox::warning(this, tr("WSIStack"),
                         tr("%1\nUsage: wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…").arg(options.error));
    return false;
  }
  if (options.paths.isEmpty() || !openPaths(options.paths)) return false;
  setRois(options.rois);
  return true;
}

void MainWindow::setCurrentSlice(int index) {
  const auto s = stack();
  if (!s || index < 0 || index >= static_cast<int>(s->size())) return;
  const bool first = m_current < 0;
  m_current = index;
  const Slice& slice = s->slice(static_cast<size_t>(index));
  m_currentPath = slice.path();
  m_strip->setCurrentRow(index);
  const int generation = ++m_openGeneration;
  m_opener->open(slice, [this, generation, first, path = slice.path()](SlidePtr slide, QString error) {
    if (generation != m_openGeneration) return;  // the user has moved on
    const QString name = QFileInfo(QString::fromStdString(path)).fileName();
    m_view->setPlaceholderText(
        error.isEmpty() ? QString() : tr("Cannot open this slice:\n%1").arg(name + QStringLiteral(": ") + error));
    SlidePtr shown = slide;
    m_registeredNote.clear();
    if (m_showRegistered && slide)
      shown = m_session->isStale() ? slide : m_registered->view(slide, path, registration(), &m_registeredNote);
    if (m_showRegistered && m_session->isStale()) m_registeredNote = tr("the registration is out of date");
    m_showingRegistered = shown != slide;
    m_view->setSlide(shown, !first && m_view->slide());  // keep the view only from a slide that was shown
    updateStatus();
    if (error.isEmpty()) return;
    m_session->excludeUnreadable(path, error);
    // Opening the stack showed an unreadable slice: show the reference (the first readable one) instead.
    if (first && referenceSlice() >= 0 && stack()->slice(size_t(referenceSlice())).path() != path)
      setCurrentSlice(referenceSlice());
  });
  updateStatus();
  Q_EMIT currentSliceChanged(index);
}

void MainWindow::nextSlice() {
  if (stack() && m_current + 1 < static_cast<int>(stack()->size())) setCurrentSlice(m_current + 1);
}

void MainWindow::previousSlice() {
  if (m_current > 0) setCurrentSlice(m_current - 1);
}

void MainWindow::updateReference() {
  // ROIs live in the reference slice's level-0 px: its size bounds them, its µm/px labels them.
  const int ref = referenceSlice();
  if (ref < 0) return;
  const Slice& slice = stack()->slice(static_cast<size_t>(ref));
  if (slice.path() == m_referenceShown) return;
  m_referenceShown = slice.path();
  const int generation = ++m_referenceOpened;
  m_opener->open(slice, [this, generation](SlidePtr slide, QString) {
    if (generation != m_referenceOpened || !slide) return;
    const cv::Size s = slide->levelSize(0);
    roiModel()->setReference(QSize(s.width, s.height), slide->mppX());
  });
}

void MainWindow::updateStatus() {
  m_roiTool->setOnReference(m_current < 0 || m_current == referenceSlice());
  QString note;
  if (m_showingRegistered) note = tr("registered");
  else if (m_showRegistered && !m_registeredNote.isEmpty()) note = tr("original: %1").arg(m_registeredNote);
  m_status->setSlice(stack() && m_current >= 0 ? m_current + 1 : 0, stack() ? int(stack()->size()) : 0, note);
}

void MainWindow::setShowRegistered(bool on) {
  if (on == m_showRegistered) return;
  m_showRegistered = on;
  m_actions->registeredSections->setChecked(on);
  QSettings().setValue(QStringLiteral("view/registered"), on);
  if (m_current >= 0) setCurrentSlice(m_current);
}

void MainWindow::onResultChanged() {
  m_registered->clear();
  m_actions->registeredSections->setEnabled(registration() != nullptr);
  if (m_showRegistered && m_current >= 0) setCurrentSlice(m_current);
}

void MainWindow::openFolderDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a folder of slides"));
  if (!dir.isEmpty()) openPaths({dir});
}

void MainWindow::openFilesDialog() {
  const QStringList files =
      QFileDialog::getOpenFileNames(this, tr("Open slide files"), QString(),
                                    tr("Slides (*.svs *.tif *.tiff *.ndpi *.vms *.vmu *.scn *.mrxs *.bif *.svslide "
                                       "*.png *.jpg *.jpeg);;All files (*)"));
  if (!files.isEmpty()) openPaths(files);
}

void MainWindow::setRoiMode(bool on) {
  m_roiTool->setActive(on);
  if (m_actions->roiMode->isChecked() != on) m_actions->roiMode->setChecked(on);
}

void MainWindow::deleteSelectedRoi() { roiModel()->removeRoi(roiModel()->selected()); }

void MainWindow::addRecent(const QStringList& paths) {
  QStringList absolute;
  for (const QString& p : paths) absolute << QFileInfo(p).absoluteFilePath();
  const QString entry = absolute.join(QLatin1Char('\n'));
  m_actions->setRecent(RecentList(kRecentStacksKey).add(entry));
}

void MainWindow::restoreSettings() {
  QSettings settings;
  if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 860);
  if (!restoreState(settings.value(QStringLiteral("window/state")).toByteArray()))
    resizeDocks({m_roiDock}, {int(kSideDockShare * width())}, Qt::Horizontal);
  m_actions->setRecent(RecentList(kRecentStacksKey).entries());
  m_showRegistered = settings.value(QStringLiteral("view/registered"), false).toBool();
  m_actions->registeredSections->setChecked(m_showRegistered);
}

bool MainWindow::mayReplaceStack() {
  return m_session->confirmStopWork(tr("Opening another stack")) && (!m_actions->openGuard || m_actions->openGuard());
}

void MainWindow::limitSideDocks() {
  QList<QDockWidget*> right;
  for (QDockWidget* d : findChildren<QDockWidget*>())
    if (dockWidgetArea(d) == Qt::RightDockWidgetArea && !d->isFloating() && d->isVisible()) right << d;
  if (right.isEmpty() || width() <= 0) return;
  int widest = 0;
  for (QDockWidget* d : right) widest = std::max(widest, d->width());
  if (widest <= kMaxSideDockShare * width()) return;
  resizeDocks(right, QList<int>(right.size(), int(kSideDockShare * width())), Qt::Horizontal);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (m_shown) return;
  m_shown = true;
  QTimer::singleShot(0, this, &MainWindow::limitSideDocks);  // after the first layout
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!m_session->confirmStopWork(tr("Quitting")) || (m_closeGuard && !m_closeGuard())) {
    e->ignore();
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  QStringList paths;
  for (const QUrl& url : e->mimeData()->urls()) {
    if (url.isLocalFile()) paths << url.toLocalFile();
  }
  if (paths.isEmpty() || !mayReplaceStack()) return;  // running work or an unsaved project: ask first
  e->acceptProposedAction();
  openPaths(paths);
}

}  // namespace wsi::ui
