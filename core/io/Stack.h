#pragma once
// An ordered stack of slide files (serial sections). Slides are opened on first use and cached;
// a slice that cannot be opened throws IoError naming its file when it is accessed, and does not
// stop the rest of the stack from opening.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/io/SlideSource.h"

namespace wsi {

struct SliceMetadata {
  cv::Size size;              // level 0
  std::optional<double> mpp;  // microns per level-0 pixel (x), when known
  std::string vendor;
  int levelCount = 0;
};

class Slice {
 public:
  Slice(std::string path, SlidePtr preopened = nullptr);

  const std::string& path() const;
  const std::string& name() const;  // file name without the folder
  bool excluded() const { return m_excluded; }
  void setExcluded(bool excluded) { m_excluded = excluded; }

  // Opens the slide on first call (thread-safe), then returns the cached one. Throws IoError.
  SlidePtr source() const;
  SliceMetadata metadata() const;  // opens the slide
  // Opens the slide if needed; the error message if it cannot be opened, empty if fine.
  std::string tryOpen() const;

 private:
  struct State;
  std::shared_ptr<State> m_state;
  bool m_excluded = false;
};

class Stack {
 public:
  // Every file with a slide or image extension in `dir` (not recursive), hidden and ".part" files
  // skipped, in natural order of the file names. Throws IoError if `dir` is not a readable folder
  // or holds no slides.
  static Stack openFolder(const std::string& dir);
  // The given files, in natural order of their names when `sort`, else as given. Throws
  // UsageError for an empty list; missing files fail when their slice is accessed.
  static Stack openFiles(const std::vector<std::string>& paths, bool sort = true);

  static bool hasSlideExtension(const std::string& path);

  size_t size() const { return m_slices.size(); }
  const Slice& slice(size_t i) const;
  Slice& slice(size_t i);

  // Moves slice `from` to position `to` (the others shift).
  void move(size_t from, size_t to);
  void setExcluded(size_t i, bool excluded);
  // Indices of the slices not excluded, in stack order.
  std::vector<size_t> activeIndices() const;

 private:
  std::vector<Slice> m_slices;
};

}  // namespace wsi
