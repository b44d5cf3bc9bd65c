#include "core/io/Stack.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <mutex>

#include "core/common/Error.h"
#include "core/io/NaturalSort.h"
#include "core/io/SlideFactory.h"

namespace wsi {

namespace fs = std::filesystem;

struct Slice::State {
  std::string path, name;
  std::mutex mutex;
  SlidePtr source;
};

Slice::Slice(std::string path, SlidePtr preopened) : m_state(std::make_shared<State>()) {
  m_state->name = fs::path(path).filename().string();
  m_state->path = std::move(path);
  m_state->source = std::move(preopened);
}

const std::string& Slice::path() const { return m_state->path; }
const std::string& Slice::name() const { return m_state->name; }

SlidePtr Slice::source() const {
  std::lock_guard lock(m_state->mutex);
  if (!m_state->source) m_state->source = openSlide(m_state->path);  // IoError names the path
  return m_state->source;
}

SliceMetadata Slice::metadata() const {
  const SlidePtr s = source();
  return {s->levelSize(0), s->mppX(), s->vendor(), s->levelCount()};
}

std::string Slice::tryOpen() const {
  try {
    source();
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

bool Stack::hasSlideExtension(const std::string& path) {
  static const std::array<const char*, 14> kExt = {".svs", ".tif", ".tiff",    ".ndpi", ".vms", ".vmu",  ".mrxs",
                                                   ".scn", ".bif", ".svslide", ".png",  ".jpg", ".jpeg", ".bmp"};
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return std::find(kExt.begin(), kExt.end(), ext) != kExt.end();
}

Stack Stack::openFolder(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw IoError(dir, "folder not found");
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "not a folder");
  std::vector<std::string> paths;
  fs::directory_iterator it(dir, ec);
  if (ec) throw IoError(dir, "cannot list folder: " + ec.message());
  for (const fs::directory_entry& e : it) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.' || e.path().extension() == ".part") continue;
    if (!e.is_regular_file(ec) || !hasSlideExtension(name)) continue;
    paths.push_back(e.path().string());
  }
  if (paths.empty()) throw IoError(dir, "no slides found in " + dir);
  return openFiles(paths, true);
}

Stack Stack::openFiles(const std::vector<std::string>& paths, bool sort) {
  if (paths.empty()) throw UsageError("stack", "no files given");
  std::vector<std::string> ordered = paths;
  if (sort) {
    std::stable_sort(ordered.begin(), ordered.end(), [](const std::string& a, const std::string& b) {
      return naturalLess(fs::path(a).filename().string(), fs::path(b).filename().string());
    });
  }
  Stack s;
  for (std::string& p : ordered) s.m_slices.emplace_back(std::move(p));
  return s;
}

const Slice& Stack::slice(size_t i) const {
  if (i >= m_slices.size()) throw UsageError("stack", "slice " + std::to_string(i) + " out of range");
  return m_slices[i];
}

Slice& Stack::slice(size_t i) {
  if (i >= m_slices.size()) throw UsageError("stack", "slice " + std::to_string(i) + " out of range");
  return m_slices[i];
}

void Stack::move(size_t from, size_t to) {
  if (from >= m_slices.size() || to >= m_slices.size()) throw UsageError("stack", "move index out of range");
  if (from < to) {
    std::rotate(m_slices.begin() + long(from), m_slices.begin() + long(from) + 1, m_slices.begin() + long(to) + 1);
  } else if (from > to) {
    std::rotate(m_slices.begin() + long(to), m_slices.begin() + long(from), m_slices.begin() + long(from) + 1);
  }
}

void Stack::setExcluded(size_t i, bool excluded) { slice(i).setExcluded(excluded); }

std::vector<size_t> Stack::activeIndices() const {
  std::vector<size_t> out;
  for (size_t i = 0; i < m_slices.size(); ++i) {
    if (!m_slices[i].excluded()) out.push_back(i);
  }
  return out;
}

}  // namespace wsi
