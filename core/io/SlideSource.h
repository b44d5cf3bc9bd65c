#pragma once
// One slide interface for every backend (OpenSlide, plain images). Reads are thread-safe.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace wsi {

struct SlideLevel {
  int64_t width = 0;
  int64_t height = 0;
  double downsample = 1.0;  // level-0 pixels per pixel of this level
};

class SlideSource {
 public:
  virtual ~SlideSource() = default;

  virtual const std::string& path() const = 0;
  // "aperio", "hamamatsu", "generic-tiff", … as OpenSlide names it; "image" for plain images.
  virtual std::string vendor() const = 0;
  virtual int levelCount() const = 0;
  virtual SlideLevel level(int index) const = 0;
  // Microns per level-0 pixel, when the file says.
  virtual std::optional<double> mppX() const = 0;
  virtual std::optional<double> mppY() const = 0;
  virtual std::map<std::string, std::string> properties() const = 0;

  // Pixels of `rect` given in the coordinates of level `level`, as RGB (channel order R,G,B),
  // CV_8UC3, rect.size(). Parts outside the slide and transparent pixels are white.
  // Throws IoError on a read failure, UsageError on a bad level or an absurd rect.
  virtual cv::Mat readRegion(int level, const cv::Rect& rect) const = 0;

  // --- helpers on top of the interface (SlideSource.cpp) ---
  cv::Size levelSize(int index) const;
  // The level whose downsample is the largest not exceeding `downsample` (OpenSlide's rule).
  int bestLevelForDownsample(double downsample) const;
  // `rect0` in level-0 coordinates, resampled to exactly `downsample` (area interpolation from the
  // best pyramid level). Output size is round(rect0.size / downsample).
  cv::Mat readRegionAt(double downsample, const cv::Rect& rect0) const;
  // The whole slide at (about) `maxSide` px on its longer side, from the best level; the exact
  // downsample used is returned in `downsampleOut`.
  cv::Mat thumbnail(int maxSide, double* downsampleOut = nullptr) const;
};

using SlidePtr = std::shared_ptr<const SlideSource>;

}  // namespace wsi
