#include "core/export/ExportParams.h"

#include "core/common/Validate.h"

namespace wsi {

std::vector<std::string> ExportParams::validate() const {
  std::vector<std::string> problems;
  check::range(problems, "downsample", downsample, 1.0, 4096.0);
  check::above(problems, "sectionThicknessUm", sectionThicknessUm, 0.0);
  check::above(problems, "bandMegabytes", bandMegabytes, 0.0);
  check::atLeast(problems, "blockColumns", blockColumns, 16);
  for (const std::string& p : fieldParams.validate()) problems.push_back("fieldParams." + p);
  return problems;
}

}  // namespace wsi
