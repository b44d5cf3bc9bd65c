#include "app/cli/CliSupport.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <utility>

#include "core/common/Error.h"
#include "core/common/RoiBoxText.h"
#include "core/io/Stack.h"

namespace wsi::cli {

std::vector<RoiSpec> parseRois(const std::vector<std::string>& texts) {
  std::vector<RoiBoxText> parsed;
  std::vector<std::string> names;
  for (const std::string& t : texts) {
    parsed.push_back(parseRoiBoxText(t));
    names.push_back(parsed.back().name);
  }
  names = withDefaultRoiNames(std::move(names));
  std::vector<RoiSpec> out;
  for (size_t k = 0; k < parsed.size(); ++k) out.push_back({names[k], parsed[k].box0});
  return out;
}

std::vector<std::string> stackFiles(const std::vector<std::string>& args) {
  Stack stack =
      args.size() == 1 && std::filesystem::is_directory(args[0]) ? Stack::openFolder(args[0]) : Stack::openFiles(args);
  std::vector<std::string> files;
  for (size_t i : stack.activeIndices()) files.push_back(stack.slice(i).path());
  return files;
}

void prepareOutputDir(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError(dir, "output path exists and is not a folder");
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !force)
    throw UsageError(dir, "output folder is not empty (use --force to write into it)");
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create output folder: " + ec.message());
}

std::vector<std::string> maskFolders(const std::string& dir, const std::vector<std::string>& rois) {
  namespace fs = std::filesystem;
  const fs::path d(dir);
  if (fs::is_regular_file(d / "masks.json")) return {d.string()};
  std::vector<std::string> out;
  for (const auto& r : rois) {
    if (!fs::is_regular_file(d / r / "masks.json"))
      throw IoError((d / r / "masks.json").string(), "no masks of ROI " + r);
    out.push_back((d / r).string());
  }
  if (!rois.empty()) return out;
  std::error_code ec;
  if (fs::is_directory(d, ec))
    for (const auto& e : fs::directory_iterator(d))
      if (fs::is_regular_file(e.path() / "masks.json")) out.push_back(e.path().string());
  if (out.empty()) throw IoError(dir, "no masks.json here or in a subfolder (run 'wsistack-cli lumen' first)");
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace wsi::cli
