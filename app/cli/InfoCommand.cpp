#include <iomanip>
#include <iostream>

#include "app/cli/Commands.h"
#include "core/io/SlideFactory.h"

namespace wsi::cli {

void addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print a slide's levels, sizes, microns per pixel and vendor");
  auto path = std::make_shared<std::string>();
  auto props = std::make_shared<bool>(false);
  cmd->add_option("slide", *path, "Slide or image file")->required();
  cmd->add_flag("--properties", *props, "Also print every vendor property");
  cmd->callback([path, props] {
    const SlidePtr slide = openSlide(*path);
    std::cout << "file:    " << slide->path() << "\n"
              << "vendor:  " << slide->vendor() << "\n"
              << "levels:  " << slide->levelCount() << "\n";
    for (int i = 0; i < slide->levelCount(); ++i) {
      const SlideLevel l = slide->level(i);
      std::cout << "  level " << i << ": " << l.width << " x " << l.height << "  downsample " << std::setprecision(6)
                << l.downsample << "\n";
    }
    auto mpp = [](const std::optional<double>& v) { return v ? std::to_string(*v) : std::string("unknown"); };
    std::cout << "mpp:     " << mpp(slide->mppX()) << " x " << mpp(slide->mppY()) << " um/px\n";
    if (*props)
      for (const auto& [k, v] : slide->properties()) std::cout << "  " << k << " = " << v << "\n";
  });
}

}  // namespace wsi::cli
