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
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "ui/main/LaunchOptions.h"
#include "ui/main/MainActions.h"
#include "ui/main/SliceOpener.h"
#include "ui/main/ThumbnailStrip.h"
#include "ui/roi/RoiListWidget.h"
#include "ui/roi/RoiModel.h"
#include "ui/roi/RoiTool.h"
#include "ui/view/SlideView.h"

// Resources of a static library must be registered explicitly (outside any namespace).
static void initResources() { Q_INIT_RESOURCE(wsistack); }

namespace wsi::ui {
namespace {
constexpr int kMaxRecent = 8;
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  initResources();
  setWindowTitle(tr("WSIStack"));
  setWindowIcon(QIcon(QStringLiteral(":/wsistack/wsistack.svg")));
  setAcceptDrops(true);
  m_rois = new RoiModel(this);
  m_view = new SlideView(this);
  m_roiTool = new RoiTool(m_rois, m_view, this);
  m_view->setOverlay(m_roiTool);
  m_opener = new SliceOpener(this);
  setCentralWidget(m_view);
  m_actions = new MainActions(this);
  createDocks();
  createStatusBar();
  connect(m_rois, &RoiModel::changed, this, &MainWindow::roisChanged);
  // A result belongs to the stack it was computed on: a new order or selection invalidates it.
  connect(this, &MainWindow::stackChanged, this, [this] {
    if (m_registration) setRegistration(nullptr);
    m_strip->setReferenceRow(referenceSlice());
  });
  connect(m_view, &SlideView::viewChanged, this, &MainWindow::updateStatus);
  connect(m_view, &SlideView::tileError, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Cannot read tiles: %1").arg(message), 10000);
  });
  connect(m_view, &SlideView::cursorMoved, this, [this](QPointF p, bool inside) {
    m_posLabel->setText(inside ? tr("x %1, y %2 px").arg(qFloor(p.x())).arg(qFloor(p.y())) : QString());
  });
  connect(m_strip, &ThumbnailStrip::sliceActivated, this, &MainWindow::setCurrentSlice);
  connect(m_strip, &ThumbnailStrip::orderChanged, this, &MainWindow::applyOrder);
  connect(m_strip, &ThumbnailStrip::inclusionChanged, this, &MainWindow::setIncluded);
  connect(m_strip, &ThumbnailStrip::referenceRequested, this, &MainWindow::setReferenceSlice);
  restoreSettings();
  updateStatus();
}

MainWindow::~MainWindow() = default;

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
  m_roiList = new RoiListWidget(m_rois, panel);
  layout->addWidget(m_roiList);
  m_roiDock = new QDockWidget(tr("ROIs"), this);
  m_roiDock->setObjectName(QStringLiteral("roiDock"));
  m_roiDock->setWidget(panel);
  addDockWidget(Qt::RightDockWidgetArea, m_roiDock);
  m_actions->viewMenu->addAction(stripDock->toggleViewAction());
  m_actions->viewMenu->addAction(m_roiDock->toggleViewAction());
}

void MainWindow::createStatusBar() {
  m_posLabel = new QLabel(this);
  m_zoomLabel = new QLabel(this);
  m_mppLabel = new QLabel(this);
  m_sliceLabel = new QLabel(this);
  m_posLabel->setMinimumWidth(150);
  for (QLabel* l : {m_posLabel, m_zoomLabel, m_mppLabel, m_sliceLabel}) {
    l->setMinimumWidth(std::max(l->minimumWidth(), 90));
    statusBar()->addPermanentWidget(l);
  }
}

QDockWidget* MainWindow::addDock(QWidget* widget, const QString& title) {
  auto* dock = new QDockWidget(title, this);
  // A fixed name (not the translated title) so that the saved layout survives a language change.
  dock->setObjectName(QStringLiteral("dock_") + QString::fromLatin1(widget->metaObject()->className()));
  dock->setWidget(widget);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  tabifyDockWidget(m_roiDock, dock);
  m_actions->viewMenu->addAction(dock->toggleViewAction());
  return dock;
}

int MainWindow::referenceSlice() const {
  if (!m_stack) return -1;
  const auto active = m_stack->activeIndices();
  for (size_t i : active)
    if (!m_referencePath.empty() && m_stack->slice(i).path() == m_referencePath) return static_cast<int>(i);
  return active.empty() ? -1 : static_cast<int>(active.front());
}

bool MainWindow::setReferenceSlice(int index) {
  if (!m_stack || index < 0 || index >= static_cast<int>(m_stack->size())) return false;
  const Slice& slice = m_stack->slice(static_cast<size_t>(index));
  if (slice.excluded()) {
    statusBar()->showMessage(tr("An excluded slice cannot be the reference: include it first."), 8000);
    return false;
  }
  if (index == referenceSlice()) return true;
  m_referencePath = slice.path();
  updateReference();
  updateStatus();
  statusBar()->showMessage(
      tr("Slice %1 is now the reference; the ROIs keep their level-0 coordinates on it.").arg(index + 1), 8000);
  Q_EMIT stackChanged();
  return true;
}

std::vector<RoiSpec> MainWindow::rois() const { return m_rois->specs(); }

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
  m_stack = stack;
  m_view->setSlide(nullptr);  // until the new stack's first slice is open
  m_rois->reset();
  m_referencePath.clear();
  m_referenceOpened = -1;
  m_strip->setStack(*m_stack);
  setWindowTitle(tr("WSIStack — %1").arg(QFileInfo(paths.front()).fileName()));
  addRecent(paths);
  m_current = -1;
  updateReference();
  setCurrentSlice(referenceSlice() >= 0 ? referenceSlice() : 0);
  Q_EMIT stackChanged();
  return true;
}

void MainWindow::setRegistration(std::shared_ptr<const StackRegistration> result) {
  m_registration = std::move(result);
  m_masks.clear();
  Q_EMIT registrationChanged();
  Q_EMIT lumenMasksChanged();
}

void MainWindow::setLumenMasks(std::vector<RegisteredMasks> masks) {
  m_masks = std::move(masks);
  Q_EMIT lumenMasksChanged();
}

void MainWindow::setRois(const std::vector<RoiItem>& rois) { m_rois->reset(rois); }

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
  if (!m_stack || index < 0 || index >= static_cast<int>(m_stack->size())) return;
  const bool first = m_current < 0;
  m_current = index;
  m_strip->setCurrentRow(index);
  const int generation = ++m_openGeneration;
  m_opener->open(m_stack->slice(static_cast<size_t>(index)), [this, generation, first](SlidePtr slide, QString error) {
    if (generation != m_openGeneration) return;  // the user has moved on
    if (!error.isEmpty()) statusBar()->showMessage(error, 10000);
    m_view->setPlaceholderText(error.isEmpty() ? QString() : tr("Cannot open this slice:\n%1").arg(error));
    m_view->setSlide(slide, !first);
    updateStatus();
  });
  updateStatus();
  Q_EMIT currentSliceChanged(index);
}

void MainWindow::nextSlice() {
  if (m_stack && m_current + 1 < static_cast<int>(m_stack->size())) setCurrentSlice(m_current + 1);
}

void MainWindow::previousSlice() {
  if (m_current > 0) setCurrentSlice(m_current - 1);
}

void MainWindow::applyOrder(const QStringList& paths) {
  if (!m_stack) return;
  auto stack = std::make_shared<Stack>(*m_stack);
  const std::string currentPath = m_current >= 0 ? stack->slice(static_cast<size_t>(m_current)).path() : "";
  for (size_t i = 0; i < static_cast<size_t>(paths.size()) && i < stack->size(); ++i) {
    for (size_t j = i; j < stack->size(); ++j) {
      if (stack->slice(j).path() == paths[static_cast<qsizetype>(i)].toStdString()) {
        stack->move(j, i);
        break;
      }
    }
  }
  m_stack = stack;
  for (size_t i = 0; i < m_stack->size(); ++i) {
    if (m_stack->slice(i).path() == currentPath) m_current = static_cast<int>(i);
  }
  updateReference();
  updateStatus();
  Q_EMIT stackChanged();
}

void MainWindow::setIncluded(int index, bool included) {
  if (!m_stack || index < 0 || index >= static_cast<int>(m_stack->size())) return;
  auto stack = std::make_shared<Stack>(*m_stack);
  stack->setExcluded(static_cast<size_t>(index), !included);
  m_stack = stack;
  updateReference();
  Q_EMIT stackChanged();
}

void MainWindow::updateReference() {
  // ROIs live in the reference slice's level-0 px: its size bounds them, its µm/px labels them.
  const int ref = referenceSlice();
  if (ref < 0) return;
  const Slice& slice = m_stack->slice(static_cast<size_t>(ref));
  const int generation = ++m_referenceOpened;
  m_opener->open(slice, [this, generation](SlidePtr slide, QString) {
    if (generation != m_referenceOpened || !slide) return;
    const cv::Size s = slide->levelSize(0);
    m_rois->setReference(QSize(s.width, s.height), slide->mppX());
  });
}

void MainWindow::updateStatus() {
  const SlidePtr& slide = m_view->slide();
  if (!slide) m_posLabel->clear();
  m_roiTool->setOnReference(m_current < 0 || m_current == referenceSlice());
  m_zoomLabel->setText(slide ? tr("Zoom %1 %").arg(m_view->scale() * 100.0, 0, 'f', m_view->scale() < 0.1 ? 1 : 0)
                             : QString());
  const auto mpp = slide ? slide->mppX() : std::nullopt;
  m_mppLabel->setText(mpp ? tr("%1 µm/px").arg(*mpp, 0, 'f', 3) : (slide ? tr("µm/px unknown") : QString()));
  m_sliceLabel->setText(m_stack && m_current >= 0 ? tr("Slice %1 / %2").arg(m_current + 1).arg(m_stack->size())
                                                  : QString());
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

void MainWindow::deleteSelectedRoi() { m_rois->removeRoi(m_rois->selected()); }

void MainWindow::addRecent(const QStringList& paths) {
  QStringList absolute;
  for (const QString& p : paths) absolute << QFileInfo(p).absoluteFilePath();
  const QString entry = absolute.join(QLatin1Char('\n'));
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentStacks")).toStringList();
  recent.removeAll(entry);
  recent.prepend(entry);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recentStacks"), recent);
  m_actions->setRecent(recent);
}

void MainWindow::restoreSettings() {
  QSettings settings;
  if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 860);
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  m_actions->setRecent(settings.value(QStringLiteral("recentStacks")).toStringList());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (m_closeGuard && !m_closeGuard()) {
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
  if (paths.isEmpty() || !m_actions->mayOpen()) return;  // unsaved project: Save/Discard/Cancel first
  e->acceptProposedAction();
  openPaths(paths);
}

}  // namespace wsi::ui
