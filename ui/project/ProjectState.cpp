#include "ui/project/ProjectState.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <algorithm>

#include "core/common/Error.h"
#include "core/io/Stack.h"
#include "ui/roi/RoiModel.h"
#include "ui/session/Session.h"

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

}  // namespace

Project projectFromSession(const Session& session, const QString& projectPath) {
  const auto stack = session.stack();
  if (!stack || stack->size() == 0) throw UsageError(projectPath.toStdString(), "no stack is open");
  Project p;
  for (size_t i = 0; i < stack->size(); ++i)
    p.slices.push_back({storedPath(stack->slice(i).path(), projectPath), stack->slice(i).excluded()});
  p.reference = std::max(0, session.referenceSlice());
  for (const RoiItem& r : session.roiModel()->items()) {
    ProjectRoi roi;
    roi.name = r.name.toStdString();
    roi.box0 = cv::Rect(r.box0.x(), r.box0.y(), r.box0.width(), r.box0.height());
    if (r.colour.isValid()) roi.colour = r.colour.name(QColor::HexRgb).toStdString();
    p.rois.push_back(std::move(roi));
  }
  p.params = session.params();
  if (const auto reg = session.result()) {
    // Dice only when it describes these ROIs (one list per ROI).
    const auto& dice = session.truthDice();
    p.setResult(*reg, dice.size() == reg->rois.size() ? dice : std::vector<std::vector<double>>{},
                session.resultInputs().params);
    for (const LumenEntry& e : session.lumen())
      p.result->lumen.push_back({e.masks, toString(e.origin), e.edited, e.notes});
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

bool applyProject(Session& session, const Project& project, QString* why) {
  std::vector<std::string> files;
  for (const ProjectSlice& sl : project.slices) files.push_back(sl.file);
  auto stack = std::make_shared<Stack>(Stack::openFiles(files, false));  // the project's order
  for (size_t i = 0; i < project.slices.size(); ++i) stack->setExcluded(i, project.slices[i].excluded);
  const Session::Loading loading(session);
  const int ref = project.reference;
  const bool refIncluded = ref >= 0 && ref < int(project.slices.size()) && !project.slices[size_t(ref)].excluded;
  if (!session.openStack(stack, refIncluded ? project.slices[size_t(ref)].file : std::string())) return false;
  session.roiModel()->reset(roiItemsFromProject(project));
  session.setParams(project.params);
  if (const auto reg = registrationForStack(project, why)) {
    // The inputs the result was computed from, as stored: a stale result stays stale.
    const RunInputs inputs{reg->files, reg->rois, reg->reference, project.result->params};
    session.setResult(reg, inputs, project.result->dicePerRoi);
    std::vector<LumenEntry> lumen;
    for (const ProjectLumen& l : project.result->lumen)
      lumen.push_back({l.masks, enumFromName<MaskOrigin>(l.origin, "lumen origin"), l.edited, l.notes});
    if (!lumen.empty()) session.setLumen(std::move(lumen), reg);
  }
  session.markClean();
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
  const StackRegistration& stored = *project.result->registration;
  auto nameOf = [](const std::string& path) { return QFileInfo(QString::fromStdString(path)).fileName(); };
  // The result names the files as they were registered; the project may have moved since (the paths
  // become those opened now) and its slices may have been reordered or excluded since the result
  // was computed (it is then stale, but it is still the result of these slides).
  std::vector<std::string> opened;
  for (const std::string& file : stored.files) {
    const auto it = std::find_if(project.slices.begin(), project.slices.end(),
                                 [&](const ProjectSlice& s) { return nameOf(s.file) == nameOf(file); });
    if (it == project.slices.end()) break;
    opened.push_back(it->file);
  }
  if (opened.size() == stored.files.size()) {
    auto reg = std::make_shared<StackRegistration>(stored);
    reg->files = opened;
    return reg;
  }
  const std::vector<std::string> active = project.activeFiles();
  QString reason;
  if (stored.files.size() != active.size()) {  // two counts: two %n strings
    const int saved = static_cast<int>(stored.files.size()), now = static_cast<int>(active.size());
    // (lupdate does not see a translate() whose count is a static_cast: plain ints here)
    const QString projectHas =
        QCoreApplication::translate("wsi::ui::ProjectController", "the project has %n active slices", nullptr, now);
    reason = QCoreApplication::translate("wsi::ui::ProjectController", "the saved result is for %n slices, %1",
                                         "%1 is \"the project has … active slices\"", saved)
                 .arg(projectHas);
  } else {
    const size_t i = opened.size();
    reason = QCoreApplication::translate("wsi::ui::ProjectController",
                                         "the saved result's slice %1 is %2, the project's is %3")
                 .arg(i + 1)
                 .arg(nameOf(stored.files[i]), nameOf(active[i]));
  }
  if (why) *why = reason;
  return nullptr;
}

}  // namespace wsi::ui
