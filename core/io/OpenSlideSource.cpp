#include "core/io/OpenSlideSource.h"

#include <openslide.h>

#include <cmath>
#include <cstdlib>

#include "core/common/Error.h"
#include "core/io/JpegTiffTiles.h"
#include "core/io/SlideFactory.h"
#include "core/io/TiffClaims.h"

namespace wsi {

struct OpenSlideSource::Handle {
  openslide_t* osr = nullptr;
  ~Handle() {
    if (osr) openslide_close(osr);
  }
};

namespace {

std::optional<double> parsePositive(const std::map<std::string, std::string>& props, const std::string& key) {
  auto it = props.find(key);
  if (it == props.end()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || !std::isfinite(v) || v <= 0) return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> mppFromProperties(const std::map<std::string, std::string>& props, char axis) {
  const std::string a(1, axis);
  if (auto mpp = parsePositive(props, "openslide.mpp-" + a)) return mpp;
  const auto res = parsePositive(props, std::string("tiff.") + char(std::toupper(axis)) + "Resolution");
  auto unit = props.find("tiff.ResolutionUnit");
  if (!res || unit == props.end()) return std::nullopt;
  double mpp = 0;
  if (unit->second == "centimeter") mpp = 10000.0 / *res;
  if (unit->second == "inch") mpp = 25400.0 / *res;
  // Scanners and converters often leave placeholder resolutions (e.g. 10 px/cm = 1000 um/px);
  // only a value in the range of microscopy is believed.
  if (mpp < kMinPlausibleMpp || mpp > kMaxPlausibleMpp) return std::nullopt;
  return mpp;
}

OpenSlideSource::OpenSlideSource(std::string path, bool directTiles)
    : m_path(std::move(path)), m_handle(std::make_unique<Handle>()) {
  const char* vendor = openslide_detect_vendor(m_path.c_str());
  m_vendor = vendor ? vendor : "unknown";
  checkTiffClaims(m_path);  // before OpenSlide allocates what a damaged directory claims
  m_handle->osr = openslide_open(m_path.c_str());
  if (!m_handle->osr) throw IoError(m_path, "OpenSlide cannot open this file (unsupported or damaged format)");
  if (const char* err = openslide_get_error(m_handle->osr)) throw IoError(m_path, std::string("OpenSlide: ") + err);
  readLevels();
  readProperties();
  // Formats whose levels are plain tiled TIFF directories without overlapping tiles: read their
  // JPEG tiles directly (OpenSlide's cairo compositing costs ~4x the decode). Others: OpenSlide.
  if (directTiles && (m_vendor == "generic-tiff" || m_vendor == "aperio"))
    m_tiles = JpegTiffTiles::open(m_path, m_levels);
}

OpenSlideSource::~OpenSlideSource() = default;

void OpenSlideSource::readLevels() {
  openslide_t* osr = m_handle->osr;
  const int32_t count = openslide_get_level_count(osr);
  if (count < 1) throw IoError(m_path, "OpenSlide reports no pyramid levels");
  for (int32_t i = 0; i < count; ++i) {
    SlideLevel l;
    openslide_get_level_dimensions(osr, i, &l.width, &l.height);
    l.downsample = openslide_get_level_downsample(osr, i);
    if (i == 0 && (l.width > kMaxSlideSide || l.height > kMaxSlideSide)) {
      throw IoError(m_path, "claimed size " + std::to_string(l.width) + " x " + std::to_string(l.height) +
                                " px is too large (at most " + std::to_string(kMaxSlideSide) + " px per side)");
    }
    if (l.width <= 0 || l.height <= 0 || !(l.downsample > 0)) {
      if (const char* err = openslide_get_error(osr)) throw IoError(m_path, std::string("OpenSlide: ") + err);
      throw IoError(m_path, "OpenSlide reports an empty level " + std::to_string(i));
    }
    m_levels.push_back(l);
  }
}

void OpenSlideSource::readProperties() {
  openslide_t* osr = m_handle->osr;
  for (const char* const* name = openslide_get_property_names(osr); name && *name; ++name) {
    const char* value = openslide_get_property_value(osr, *name);
    m_properties[*name] = value ? value : "";
  }
  m_mppX = mppFromProperties(m_properties, 'x');
  m_mppY = mppFromProperties(m_properties, 'y');
  if (m_mppX && !m_mppY) m_mppY = m_mppX;
  if (m_mppY && !m_mppX) m_mppX = m_mppY;
}

SlideLevel OpenSlideSource::level(int index) const {
  if (index < 0 || index >= levelCount()) {
    throw UsageError(
        m_path, "level " + std::to_string(index) + " out of range (slide has " + std::to_string(levelCount()) + ")");
  }
  return m_levels[size_t(index)];
}

cv::Mat OpenSlideSource::readRegion(int lv, const cv::Rect& rect) const {
  const SlideLevel l = level(lv);
  if (rect.width <= 0 || rect.height <= 0) throw UsageError(m_path, "empty region");
  if (int64_t(rect.width) * rect.height > kMaxReadPixels) {
    throw UsageError(m_path, "region of " + std::to_string(rect.width) + " x " + std::to_string(rect.height) +
                                 " px is too large for one read");
  }
  cv::Mat out(rect.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect inside = rect & cv::Rect(0, 0, int(l.width), int(l.height));
  if (inside.empty()) return out;
  if (m_tiles && m_tiles->hasLevel(lv)) {
    cv::Mat dst = out(inside - rect.tl());
    if (m_tiles->read(lv, inside, dst)) return out;  // else OpenSlide below reads (and reports) it
  }
  std::vector<uint32_t> argb(size_t(inside.width) * size_t(inside.height));
  const auto x0 = int64_t(std::llround(inside.x * l.downsample));
  const auto y0 = int64_t(std::llround(inside.y * l.downsample));
  openslide_read_region(m_handle->osr, argb.data(), x0, y0, lv, inside.width, inside.height);
  if (const char* err = openslide_get_error(m_handle->osr)) throw IoError(m_path, std::string("OpenSlide: ") + err);
  // Premultiplied ARGB composited on white: c + (255 - a).
  for (int r = 0; r < inside.height; ++r) {
    const uint32_t* s = argb.data() + size_t(r) * size_t(inside.width);
    uint8_t* d = out.ptr<uint8_t>(r + inside.y - rect.y) + 3 * (inside.x - rect.x);
    for (int c = 0; c < inside.width; ++c) {
      const uint32_t p = s[c];
      const uint32_t white = 255 - (p >> 24);
      d[3 * c] = uint8_t(std::min<uint32_t>(255, ((p >> 16) & 0xff) + white));
      d[3 * c + 1] = uint8_t(std::min<uint32_t>(255, ((p >> 8) & 0xff) + white));
      d[3 * c + 2] = uint8_t(std::min<uint32_t>(255, (p & 0xff) + white));
    }
  }
  return out;
}

}  // namespace wsi
