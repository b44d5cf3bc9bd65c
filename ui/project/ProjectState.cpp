#include "ui/project/ProjectState.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "core/common/Error.h"
#include "core/io/Stack.h"
#include "ui/main/MainWindow.h"
#include "ui/main/ThumbnailStrip.h"
#include "ui/roi/RoiModel.h"
#include "ui/view/SlideView.h"

namespace wsi::ui {
namespace {

// Relative to the project's folder when the slide lies inside it (a project moved together with
// its slides keeps working), absolute otherwise.
std::string storedPath(const std::string& file, const QString& projectPath) {
  const QString abs = QFileInfo(QString::fromStdString(file)).absoluteFilePath();
  if (projectPath.isEmpty()) return abs.toStdString();
  const QDir dir = QFileInfo(projectPath).absoluteDir();
  const QString rel = dir.relativeFilePath(abs);
  if (rel.startsWith(QLatin1String("..")) || QDir::isAbsolutePath(rel)) return abs.toStdString();
  return rel.toStdString();
}

// Switching slices keeps the view's centre and zoom; while the first slice of the new stack is still
// opening there is nothing to keep, so the reference slice is fitted once it is shown.
void fitWhenShown(MainWindow& window, const std::string& path) {
  auto* once = new QObject(&window);
  SlideView* view = window.slideView();
  QObject::connect(view, &SlideView::viewChanged, once, [view, once, path] {
    if (!view->slide() || view->slide()->path() != path) return;
    QObject::disconnect(view, nullptr, once, nullptr);
    once->deleteLater();
    view->fitToWindow();
  });
  // Given up when the stack changes again first.
  QObject::connect(&window, &MainWindow::stackChanged, once, &QObject::deleteLater);
}

}  // namespace

Project projectFromWindow(const MainWindow& window, const RegistrationParams& params,
                          const std::vector<std::vector<double>>& dicePerRoi, const QString& projectPath) {
  const auto stack = window.stack();
  if (!stack || stack->size() == 0) throw UsageError(projectPath.toStdString(), "no stack is open");
  Project p;
  for (size_t i = 0; i < stack->size(); ++i)
    p.slices.push_back({storedPath(stack->slice(i).path(), projectPath), stack->slice(i).excluded()});
  p.reference = std::max(0, window.referenceSlice());
  for (const RoiItem& r : window.roiModel()->items()) {
    ProjectRoi roi;
    roi.name = r.name.toStdString();
    roi.box0 = cv::Rect(r.box0.x(), r.box0.y(), r.box0.width(), r.box0.height());
    if (r.colour.isValid()) roi.colour = r.colour.name(QColor::HexRgb).toStdString();
    p.rois.push_back(std::move(roi));
  }
  p.params = params;
  if (const auto reg = window.registration()) {
    // Dice only when it describes these ROIs (one list per ROI).
    const bool diceFits = dicePerRoi.size() == reg->rois.size();
    p.setResult(*reg, diceFits ? dicePerRoi : std::vector<std::vector<double>>{});
  }
  return p;
}

QStringList missingSlides(const Project& project) {
  QStringList out;
  for (const ProjectSlice& s : project.slices) {
    const QString f = QString::fromStdString(s.file);
    if (!QFileInfo::exists(f)) out << QDir::toNativeSeparators(f);
  }
  return out;
}

bool applyProjectStack(MainWindow& window, const Project& project) {
  QStringList files;
  for (const ProjectSlice& s : project.slices) files << QString::fromStdString(s.file);
  if (files.isEmpty() || !window.openPaths(files)) return false;
  // openPaths sorts the files by name: move each slice to its place, then apply the exclusions,
  // both through the strip so that the window, the strip and the signals agree.
  ThumbnailStrip* strip = window.thumbnailStrip();
  for (int i = 0; i < files.size(); ++i) {
    const QStringList order = strip->order();
    const int j = int(order.indexOf(files[i], i));
    if (j > i) strip->moveSlice(j, i);
  }
  for (int i = 0; i < files.size(); ++i) {
    const bool included = !project.slices[size_t(i)].excluded;
    if (strip->isIncluded(i) != included) strip->setIncluded(i, included);
  }
  const int wanted = project.reference;
  if (wanted >= 0 && wanted < int(project.slices.size()) && !project.slices[size_t(wanted)].excluded)
    window.setReferenceSlice(wanted);
  const int ref = window.referenceSlice();
  if (ref >= 0 && ref != window.currentSlice()) {
    fitWhenShown(window, window.stack()->slice(size_t(ref)).path());
    window.setCurrentSlice(ref);
  }
  return true;
}

std::vector<RoiItem> roiItemsFromProject(const Project& project) {
  std::vector<RoiItem> out;
  for (const ProjectRoi& r : project.rois) {
    const cv::Rect& b = r.box0;
    out.push_back(RoiItem{QString::fromStdString(r.name), QRect(b.x, b.y, b.width, b.height),
                          QColor(QString::fromStdString(r.colour))});
  }
  return out;
}

std::shared_ptr<const StackRegistration> registrationForStack(const Project& project, QString* why) {
  if (!project.result || !project.result->registration) return nullptr;
  const std::vector<std::string> active = project.activeFiles();
  const StackRegistration& stored = *project.result->registration;
  auto fail = [&](const QString& reason) -> std::shared_ptr<const StackRegistration> {
    if (why) *why = reason;
    return nullptr;
  };
  if (stored.files.size() != active.size()) {  // two counts: two %n strings
    const int saved = static_cast<int>(stored.files.size()), now = static_cast<int>(active.size());
    // (lupdate does not see a translate() whose count is a static_cast: plain ints here)
    const QString projectHas =
        QCoreApplication::translate("wsi::ui::ProjectController", "the project has %n active slices", nullptr, now);
    return fail(QCoreApplication::translate("wsi::ui::ProjectController", "the saved result is for %n slices, %1",
                                            "%1 is \"the project has … active slices\"", saved)
                    .arg(projectHas));
  }
  // The result names the files as they were registered; the project may have moved since, so the
  // names must agree and the paths become those opened now.
  for (size_t i = 0; i < active.size(); ++i) {
    const QString a = QFileInfo(QString::fromStdString(stored.files[i])).fileName();
    const QString b = QFileInfo(QString::fromStdString(active[i])).fileName();
    if (a != b)
      return fail(QCoreApplication::translate("wsi::ui::ProjectController",
                                              "the saved result's slice %1 is %2, the project's is %3")
                      .arg(i + 1)
                      .arg(a, b));
  }
  auto reg = std::make_shared<StackRegistration>(stored);
  reg->files = active;
  return reg;
}

}  // namespace wsi::ui
