#include "app/cli/CliSupport.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "core/common/Error.h"
#include "core/io/Stack.h"

namespace wsi::cli {

RoiSpec parseRoi(const std::string& text, int k) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ',');) parts.push_back(p);
  if (parts.size() != 4 && parts.size() != 5) throw UsageError("--roi " + text, "expected x,y,w,h[,name]");
  int v[4];
  for (int i = 0; i < 4; ++i) {
    size_t used = 0;
    try {
      v[i] = std::stoi(parts[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != parts[i].size()) throw UsageError("--roi " + text, "'" + parts[i] + "' is not a whole number");
  }
  if (v[2] <= 0 || v[3] <= 0) throw UsageError("--roi " + text, "width and height must be positive");
  return {parts.size() == 5 ? parts[4] : "roi" + std::to_string(k), cv::Rect(v[0], v[1], v[2], v[3])};
}

std::vector<std::string> stackFiles(const std::vector<std::string>& args) {
  Stack stack = args.size() == 1 && std::filesystem::is_directory(args[0]) ? Stack::openFolder(args[0])
                                                                           : Stack::openFiles(args);
  std::vector<std::string> files;
  for (size_t i : stack.activeIndices()) files.push_back(stack.slice(i).path());
  return files;
}

void prepareOutputDir(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw UsageError(dir, "output path exists and is not a folder");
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
    if (!fs::is_regular_file(d / r / "masks.json")) throw IoError((d / r / "masks.json").string(), "no masks of ROI " + r);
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
