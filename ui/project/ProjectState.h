#pragma once
// Conversions between the main window's state and a core Project (core/project/Project.h): what
// Save Project writes and what Open Project puts back. No dialogs here (ProjectController asks).
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

#include "core/project/Project.h"

namespace wsi::ui {

class MainWindow;
struct RoiItem;

// Everything the window holds, as a project to be saved at `projectPath`: slices in stack order
// with their exclusions (paths relative to the project's folder when inside it), the reference
// (first active slice), the ROIs with colours, `params` and, when the window holds a
// registration, the result with `dicePerRoi`. Throws UsageError when no stack is open.
Project projectFromWindow(const MainWindow& window, const RegistrationParams& params,
                          const std::vector<std::vector<double>>& dicePerRoi, const QString& projectPath);

// The slide files of `project` that do not exist (as stored, resolved against the project folder).
QStringList missingSlides(const Project& project);

// Opens the project's slices in the window in the project's order with its exclusions (through
// the thumbnail strip, as a user would) and shows the reference slice. False when opening failed
// (MainWindow shows why).
bool applyProjectStack(MainWindow& window, const Project& project);

std::vector<RoiItem> roiItemsFromProject(const Project& project);

// The project's registration adapted to the slices as opened now (paths of the active slices), or
// null when there is none or it does not fit the active slices (`why` then says so, translated).
std::shared_ptr<const StackRegistration> registrationForStack(const Project& project, QString* why);

}  // namespace wsi::ui
