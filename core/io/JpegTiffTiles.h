#pragma once
// Direct reads of JPEG-compressed tiled TIFF pyramids (what PyramidTiffWriter writes, OpenSlide's
// "generic-tiff" and most Aperio files): the raw tile bytes by pread, decoded with libjpeg straight
// into RGB. OpenSlide decodes the same tiles but composites them with cairo (CAIRO_OPERATOR_SATURATE)
// and returns premultiplied ARGB, which costs ~4x the decode itself. Thread-safe: no shared state
// after open() but the read-only tables and the file descriptor (pread).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/io/SlideSource.h"

namespace wsi {

class JpegTiffTiles {
 public:
  // A reader for every level of `levels` (OpenSlide's level sizes) that has a tiled JPEG TIFF
  // directory of exactly that size with 8-bit RGB/YCbCr samples; null if no level qualifies or the
  // file is not a TIFF. Never throws.
  static std::unique_ptr<JpegTiffTiles> open(const std::string& path, const std::vector<SlideLevel>& levels);
  ~JpegTiffTiles();
  JpegTiffTiles(const JpegTiffTiles&) = delete;
  JpegTiffTiles& operator=(const JpegTiffTiles&) = delete;

  bool hasLevel(int level) const;
  // Decodes the tiles under `rect` (inside level `level`) into `out` (CV_8UC3 RGB, rect.size()).
  // False (out partly written) on a missing tile or a decode error: the caller falls back.
  bool read(int level, const cv::Rect& rect, cv::Mat& out) const;

 private:
  struct Level {
    bool usable = false;
    int width = 0, height = 0, tileW = 0, tileH = 0, tilesX = 0, tilesY = 0;
    bool rgbColorSpace = false;   // JPEG data stored as RGB, not YCbCr
    std::vector<uint8_t> tables;  // JPEGTables (abbreviated streams), may be empty
    std::vector<uint64_t> offsets, counts;
  };
  JpegTiffTiles() = default;
  bool decodeTile(const Level& l, int tx, int ty, cv::Mat& rgb) const;

  int m_fd = -1;
  std::vector<Level> m_levels;
};

}  // namespace wsi
