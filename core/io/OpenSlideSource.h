#pragma once
// SlideSource over the OpenSlide C library (Aperio, Hamamatsu, generic tiled TIFF, MIRAX, …).
#include <memory>
#include <string>
#include <vector>

#include "core/io/SlideSource.h"

namespace wsi {

class OpenSlideSource : public SlideSource {
 public:
  // Opens `path`; throws IoError with OpenSlide's own error string when it fails, and refuses a
  // level-0 side beyond kMaxSlideSide before anything is allocated. With directTiles, JPEG tiles of
  // generic-tiff and Aperio files are decoded directly (JpegTiffTiles) instead of through OpenSlide.
  explicit OpenSlideSource(std::string path, bool directTiles = true);
  ~OpenSlideSource() override;
  OpenSlideSource(const OpenSlideSource&) = delete;
  OpenSlideSource& operator=(const OpenSlideSource&) = delete;

  const std::string& path() const override { return m_path; }
  std::string vendor() const override { return m_vendor; }
  int levelCount() const override { return int(m_levels.size()); }
  SlideLevel level(int index) const override;
  std::optional<double> mppX() const override { return m_mppX; }
  std::optional<double> mppY() const override { return m_mppY; }
  std::map<std::string, std::string> properties() const override { return m_properties; }
  cv::Mat readRegion(int level, const cv::Rect& rect) const override;

  // Largest number of pixels one readRegion call may ask for.
  static constexpr int64_t kMaxReadPixels = int64_t(1) << 28;

 private:
  void readProperties();
  void readLevels();

  std::string m_path;
  std::string m_vendor;
  struct Handle;
  std::unique_ptr<Handle> m_handle;
  // Direct JPEG tile reads for the levels that allow them (generic-tiff, Aperio); else null.
  std::unique_ptr<class JpegTiffTiles> m_tiles;
  std::vector<SlideLevel> m_levels;
  std::map<std::string, std::string> m_properties;
  std::optional<double> m_mppX, m_mppY;
};

// Microns per pixel from OpenSlide's properties: openslide.mpp-x/y, else the TIFF resolution tags
// (tiff.XResolution/YResolution with tiff.ResolutionUnit centimeter or inch) when the result lies in
// [kMinPlausibleMpp, kMaxPlausibleMpp] (placeholder resolutions are ignored). `axis` is 'x' or 'y'.
constexpr double kMinPlausibleMpp = 0.01;
constexpr double kMaxPlausibleMpp = 100.0;
std::optional<double> mppFromProperties(const std::map<std::string, std::string>& props, char axis);

}  // namespace wsi
