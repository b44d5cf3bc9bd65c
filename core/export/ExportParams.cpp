#include "core/export/ExportParams.h"

#include <cmath>


namespace wsi {
std::vector<std::string> ExportParams::validate() const {
  std::vector<std::string> problems;
  if (!(std::isfinite(downsample) && downsample >= 1 && downsample <= 4096))
    problems.push_back("downsample: must be in [1, 4096], got " + std::to_string(downsample));
  if (!(std::isfinite(sectionThicknessUm) && sectionThicknessUm > 0))
    problems.push_back("sectionThicknessUm: must be > 0, got " + std::to_string(sectionThicknessUm));
  if (!(std::isfinite(bandMegabytes) && bandMegabytes > 0))
    problems.push_back("bandMegabytes: must be > 0, got " + std::to_string(bandMegabytes));
  if (blockColumns < 16) problems.push_back("blockColumns: must be >= 16, got " + std::to_string(blockColumns));
  return problems;
}

}  // namespace wsi
