#pragma once
// Command line of the desktop application: `wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…`
// (level-0 px of the reference slice).
#include <QString>
#include <QStringList>
#include <vector>

#include "ui/roi/RoiModel.h"

namespace wsi::ui {

struct LaunchOptions {
  QStringList paths;          // one folder, or slide files
  std::vector<RoiItem> rois;  // colours left invalid: the model assigns them
  QString error;              // empty when the arguments are fine
};

// `args` without the program name.
LaunchOptions parseLaunchArguments(const QStringList& args);

}  // namespace wsi::ui
