#include "ui/main/MainActions.h"

#include <QAction>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>

#include "ui/main/MainWindow.h"
#include "ui/roi/RoiModel.h"
#include "ui/view/Magnification.h"
#include "ui/view/OverviewNavigator.h"
#include "ui/view/SlideView.h"

namespace wsi::ui {

MainActions::MainActions(MainWindow* window) : QObject(window), m_window(window) {
  createFileMenu();
  createEditMenu();
  createViewMenu();
  createToolBar();
}

void MainActions::createFileMenu() {
  fileMenu = m_window->menuBar()->addMenu(tr("&File"));
  openFolder = fileMenu->addAction(tr("Open &Folder…"), this, [this] {
    if (mayOpen()) m_window->openFolderDialog();
  });
  openFolder->setShortcut(QKeySequence::Open);
  openFiles = fileMenu->addAction(tr("Open F&iles…"), this, [this] {
    if (mayOpen()) m_window->openFilesDialog();
  });
  recentMenu = fileMenu->addMenu(tr("&Recent Stacks"));
  fileMenu->addSeparator();
  quit = fileMenu->addAction(tr("&Quit"), m_window, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
}

bool MainActions::mayOpen() const { return m_window->mayReplaceStack(); }

void MainActions::createEditMenu() {
  editMenu = m_window->menuBar()->addMenu(tr("&Edit"));
  // Through the model, which asks its edit guard (a running registration) first.
  RoiModel* model = m_window->roiModel();
  QUndoStack* stack = model->undoStack();
  undo = new QAction(tr("&Undo"), this);
  redo = new QAction(tr("&Redo"), this);
  connect(undo, &QAction::triggered, model, &RoiModel::undo);
  connect(redo, &QAction::triggered, model, &RoiModel::redo);
  connect(stack, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(stack, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  connect(stack, &QUndoStack::undoTextChanged, undo,
          [this](const QString& t) { undo->setText(t.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(t)); });
  connect(stack, &QUndoStack::redoTextChanged, redo,
          [this](const QString& t) { redo->setText(t.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(t)); });
  undo->setEnabled(stack->canUndo());
  redo->setEnabled(stack->canRedo());
  undo->setShortcuts({QKeySequence::Undo});
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  editMenu->addAction(undo);
  editMenu->addAction(redo);
  editMenu->addSeparator();
  roiMode = editMenu->addAction(tr("&ROI Tool"));
  roiMode->setCheckable(true);
  roiMode->setShortcut(Qt::Key_R);
  roiMode->setToolTip(tr("Draw, move and resize ROIs (R)"));
  connect(roiMode, &QAction::toggled, m_window, &MainWindow::setRoiMode);
  deleteRoi = editMenu->addAction(tr("&Delete ROI"), m_window, &MainWindow::deleteSelectedRoi);
  deleteRoi->setShortcut(QKeySequence::Delete);
  editMenu->addSeparator();
  useAsReference = editMenu->addAction(tr("Use Current Slice as Re&ference"), m_window,
                                       [this] { m_window->setReferenceSlice(m_window->currentSlice()); });
  useAsReference->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  useAsReference->setToolTip(tr("Register the stack onto the current slice; the ROIs are drawn on it (Ctrl+R)"));
}

void MainActions::createViewMenu() {
  viewMenu = m_window->menuBar()->addMenu(tr("&View"));
  SlideView* view = m_window->slideView();
  zoomIn = viewMenu->addAction(tr("Zoom &In"), view, &SlideView::zoomIn);
  zoomIn->setShortcuts({QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal), QKeySequence::ZoomIn});
  zoomOut = viewMenu->addAction(tr("Zoom &Out"), view, &SlideView::zoomOut);
  zoomOut->setShortcuts({QKeySequence(Qt::Key_Minus), QKeySequence::ZoomOut});
  actualSize = viewMenu->addAction(tr("&Actual Size"), view, &SlideView::actualSize);
  actualSize->setShortcut(Qt::Key_0);
  fit = viewMenu->addAction(tr("&Fit to Window"), view, &SlideView::fitToWindow);
  fit->setShortcut(Qt::Key_F);
  viewMenu->addSeparator();
  nextSlice = viewMenu->addAction(tr("&Next Slice"), m_window, &MainWindow::nextSlice);
  nextSlice->setShortcuts({QKeySequence(Qt::Key_PageDown), QKeySequence(Qt::Key_Right)});
  previousSlice = viewMenu->addAction(tr("&Previous Slice"), m_window, &MainWindow::previousSlice);
  previousSlice->setShortcuts({QKeySequence(Qt::Key_PageUp), QKeySequence(Qt::Key_Left)});
  registeredSections = viewMenu->addAction(tr("&Registered Sections"), m_window, &MainWindow::setShowRegistered);
  registeredSections->setCheckable(true);
  registeredSections->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
  registeredSections->setToolTip(
      tr("Show every section in the reference frame, through its merged field (each "
         "ROI's transform over its box, smooth in between); off: the original slides"));
  registeredSections->setEnabled(false);  // until there is a registration
  viewMenu->addSeparator();
  createViewerActions();
  viewMenu->addSeparator();
}

void MainActions::createViewerActions() {
  SlideView* view = m_window->slideView();
  QMenu* zoom = viewMenu->addMenu(tr("&Magnification"));
  int key = Qt::Key_1;
  for (double m : kMagnificationPresets) {
    QAction* a = zoom->addAction(magnificationText(m), this, [this, view, m] {
      if (!zoomToMagnification(*view, m))
        m_window->statusBar()->showMessage(tr("This slide does not record its µm per pixel: no magnification."), 8000);
    });
    a->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(key++)));
    a->setToolTip(tr("Show the slide as at %1 (10 µm per screen pixel at 1×)").arg(magnificationText(m)));
    magnifications << a;
  }
  scaleBar = viewMenu->addAction(tr("Scale &Bar"), view, &SlideView::setScaleBarVisible);
  scaleBar->setCheckable(true);
  scaleBar->setChecked(view->scaleBarVisible());
  overview = viewMenu->addAction(tr("&Overview"), view->navigator(), &OverviewNavigator::setEnabledByUser);
  overview->setCheckable(true);
  overview->setChecked(view->navigator()->isEnabledByUser());
  overview->setToolTip(tr("A thumbnail of the whole slide with the visible part framed; click it to move"));
}

void MainActions::createToolBar() {
  toolBar = m_window->addToolBar(tr("Main"));
  toolBar->setObjectName(QStringLiteral("mainToolBar"));
  toolBar->addAction(openFolder);
  toolBar->addSeparator();
  toolBar->addAction(roiMode);
  toolBar->addAction(undo);
  toolBar->addAction(redo);
  toolBar->addSeparator();
  toolBar->addAction(zoomOut);
  toolBar->addAction(zoomIn);
  toolBar->addAction(fit);
  for (QAction* a : magnifications) toolBar->addAction(a);
  toolBar->addSeparator();
  toolBar->addAction(previousSlice);
  toolBar->addAction(nextSlice);
}

void MainActions::setRecent(const QStringList& entries) {
  recentMenu->clear();
  for (const QString& entry : entries) {
    const QStringList paths = entry.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    if (paths.isEmpty()) continue;
    const QString label =
        paths.size() == 1 ? paths.front() : tr("%1 files in %2").arg(paths.size()).arg(QFileInfo(paths.front()).path());
    recentMenu->addAction(label, m_window, [this, paths] {
      if (mayOpen()) m_window->openPaths(paths);
    });
  }
  recentMenu->setEnabled(!recentMenu->isEmpty());
}

}  // namespace wsi::ui
