#include <filesystem>
#include <iostream>

#include "app/cli/Commands.h"
#include "core/metrics/GroundTruth.h"
#include "core/register/RegistrationIo.h"

namespace wsi::cli {

void addRoisCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("rois", "Print the ROIs of a generated stack or a transforms.json, one x,y,w,h,name a line");
  auto path = std::make_shared<std::string>();
  cmd->add_option("source", *path, "A generated stack folder (ground_truth.json) or a transforms.json file")
      ->required();
  cmd->callback([path] {
    auto print = [](const cv::Rect& b, const std::string& name) {
      std::cout << b.x << ',' << b.y << ',' << b.width << ',' << b.height << ',' << name << "\n";
    };
    if (std::filesystem::is_directory(*path)) {
      for (const auto& v : readGroundTruth(*path).vessels) print(v.roi, v.id);
    } else {
      for (const auto& r : readTransformsJson(*path).rois) print(r.box0, r.name);
    }
  });
}

}  // namespace wsi::cli
