#pragma once
// Conversions between the session (ui/session/Session.h) and a core Project
// (core/project/Project.h): what Save Project writes and what Open Project puts back. No dialogs
// here (ProjectController asks).
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

#include "core/project/Project.h"

namespace wsi::ui {

class Session;
struct RoiItem;

// Everything the session holds, as a project to be saved at `projectPath` (empty: absolute paths):
// slices in stack order with their exclusions (paths relative to the project's folder when inside
// it), the reference, the ROIs with colours, the parameters and, when there is a result, the
// result with the generator-truth Dice and the lumen masks. Throws UsageError when no stack is open.
Project projectFromSession(const Session& session, const QString& projectPath);

// The slide files of `project` that do not exist (as stored, resolved against the project folder).
QStringList missingSlides(const Project& project);

// Replaces the session by the project: its stack in its order with its exclusions and reference,
// its ROIs and parameters, and its result (with Dice and masks) when it fits the slices. False when
// the session refused (running work was kept). `why` says why a result was not restored.
bool applyProject(Session& session, const Project& project, QString* why);

std::vector<RoiItem> roiItemsFromProject(const Project& project);

// The project's registration adapted to the slices as opened now (paths of the active slices), or
// null when there is none or it does not fit the active slices (`why` then says so, translated).
std::shared_ptr<const StackRegistration> registrationForStack(const Project& project, QString* why);

}  // namespace wsi::ui
