#include "core/io/JpegTiffTiles.h"

#include <fcntl.h>
#include <tiffio.h>
#include <unistd.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

// jpeglib.h needs <cstdio> first.
#include <jpeglib.h>

#include "core/io/TiffClaims.h"

namespace wsi {
namespace {

constexpr uint64_t kMaxTileBytes = 64u << 20;

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
};

void onJpegError(j_common_ptr cinfo) { std::longjmp(reinterpret_cast<JpegError*>(cinfo->err)->jump, 1); }
// A warning (truncated or corrupt data) fails the tile too: OpenSlide then reads it and reports
// the damage instead of the direct path showing a half-decoded tile.
void onJpegWarning(j_common_ptr cinfo, int level) {
  if (level < 0) onJpegError(cinfo);
}
void onJpegMessage(j_common_ptr) {}

// Decodes one JPEG tile (with optional abbreviated-stream tables) into `dst` (w x h x 3, `step`).
// Plain C control flow only: longjmp must not skip C++ destructors.
bool decodeJpeg(const uint8_t* tables, size_t tablesSize, const uint8_t* data, size_t size, bool rgbColorSpace,
                uint8_t* dst, size_t step, int w, int h) {
  jpeg_decompress_struct d;
  JpegError err;
  d.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = onJpegError;
  err.mgr.emit_message = onJpegWarning;
  err.mgr.output_message = onJpegMessage;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&d);
    return false;
  }
  jpeg_create_decompress(&d);
  if (tablesSize > 0) {
    jpeg_mem_src(&d, tables, static_cast<unsigned long>(tablesSize));
    jpeg_read_header(&d, FALSE);
  }
  jpeg_mem_src(&d, data, static_cast<unsigned long>(size));
  if (jpeg_read_header(&d, TRUE) != JPEG_HEADER_OK || d.num_components != 3 || int(d.image_width) != w ||
      int(d.image_height) != h) {
    jpeg_destroy_decompress(&d);
    return false;
  }
  if (rgbColorSpace) d.jpeg_color_space = JCS_RGB;
  d.out_color_space = JCS_RGB;
  jpeg_start_decompress(&d);
  while (d.output_scanline < d.output_height) {
    JSAMPROW row = dst + size_t(d.output_scanline) * step;
    jpeg_read_scanlines(&d, &row, 1);
  }
  jpeg_finish_decompress(&d);
  jpeg_destroy_decompress(&d);
  return true;
}

template <typename T>
bool getField(TIFF* tif, ttag_t tag, T& value) {
  return TIFFGetField(tif, tag, &value) == 1;
}

}  // namespace

std::unique_ptr<JpegTiffTiles> JpegTiffTiles::open(const std::string& path, const std::vector<SlideLevel>& levels) {
  TIFF* tif = openTiffQuietly(path);  // messages dropped: vendor tags, or not a TIFF (we fall back)
  if (!tif) return nullptr;
  std::unique_ptr<JpegTiffTiles> r(new JpegTiffTiles);
  r->m_levels.resize(levels.size());
  bool any = false;
  do {
    uint32_t w = 0, h = 0, tw = 0, th = 0;
    uint16_t compression = 0, spp = 0, bps = 0, planar = PLANARCONFIG_CONTIG, photometric = 0;
    if (!TIFFIsTiled(tif) || !getField(tif, TIFFTAG_IMAGEWIDTH, w) || !getField(tif, TIFFTAG_IMAGELENGTH, h) ||
        !getField(tif, TIFFTAG_TILEWIDTH, tw) || !getField(tif, TIFFTAG_TILELENGTH, th) ||
        !getField(tif, TIFFTAG_COMPRESSION, compression) || compression != COMPRESSION_JPEG)
      continue;
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &bps);
    TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
    getField(tif, TIFFTAG_PHOTOMETRIC, photometric);
    if (spp != 3 || bps != 8 || planar != PLANARCONFIG_CONTIG || tw == 0 || th == 0 ||
        (photometric != PHOTOMETRIC_YCBCR && photometric != PHOTOMETRIC_RGB))
      continue;
    for (size_t i = 0; i < levels.size(); ++i) {
      Level& l = r->m_levels[i];
      if (l.usable || levels[i].width != int64_t(w) || levels[i].height != int64_t(h)) continue;
      l.width = int(w), l.height = int(h), l.tileW = int(tw), l.tileH = int(th);
      l.tilesX = int((w + tw - 1) / tw), l.tilesY = int((h + th - 1) / th);
      l.rgbColorSpace = photometric == PHOTOMETRIC_RGB;
      const size_t n = size_t(l.tilesX) * size_t(l.tilesY);
      uint64_t *offsets = nullptr, *counts = nullptr;
      if (TIFFNumberOfTiles(tif) != n || !getField(tif, TIFFTAG_TILEOFFSETS, offsets) ||
          !getField(tif, TIFFTAG_TILEBYTECOUNTS, counts) || !offsets || !counts)
        break;
      l.offsets.assign(offsets, offsets + n);
      l.counts.assign(counts, counts + n);
      uint32_t tablesSize = 0;
      void* tables = nullptr;
      if (TIFFGetField(tif, TIFFTAG_JPEGTABLES, &tablesSize, &tables) == 1 && tables && tablesSize > 4) {
        const auto* p = static_cast<const uint8_t*>(tables);
        l.tables.assign(p, p + tablesSize);
      }
      l.usable = any = true;
      break;
    }
  } while (TIFFReadDirectory(tif));
  TIFFClose(tif);
  if (!any) return nullptr;
  r->m_fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (r->m_fd < 0) return nullptr;
  return r;
}

JpegTiffTiles::~JpegTiffTiles() {
  if (m_fd >= 0) ::close(m_fd);
}

bool JpegTiffTiles::hasLevel(int level) const {
  return level >= 0 && size_t(level) < m_levels.size() && m_levels[size_t(level)].usable;
}

bool JpegTiffTiles::decodeTile(const Level& l, int tx, int ty, cv::Mat& rgb) const {
  const size_t index = size_t(ty) * size_t(l.tilesX) + size_t(tx);
  const uint64_t offset = l.offsets[index], count = l.counts[index];
  if (count == 0 || count > kMaxTileBytes) return false;
  thread_local std::vector<uint8_t> raw;
  raw.resize(size_t(count));
  if (::pread(m_fd, raw.data(), size_t(count), off_t(offset)) != ssize_t(count)) return false;
  rgb.create(l.tileH, l.tileW, CV_8UC3);
  return decodeJpeg(l.tables.data(), l.tables.size(), raw.data(), raw.size(), l.rgbColorSpace, rgb.data, rgb.step,
                    l.tileW, l.tileH);
}

bool JpegTiffTiles::read(int level, const cv::Rect& rect, cv::Mat& out) const {
  if (!hasLevel(level)) return false;
  const Level& l = m_levels[size_t(level)];
  if ((rect & cv::Rect(0, 0, l.width, l.height)) != rect || out.size() != rect.size() || out.type() != CV_8UC3)
    return false;
  thread_local cv::Mat tile;  // one tile buffer per reading thread, no allocation per tile
  for (int ty = rect.y / l.tileH; ty <= (rect.y + rect.height - 1) / l.tileH; ++ty) {
    for (int tx = rect.x / l.tileW; tx <= (rect.x + rect.width - 1) / l.tileW; ++tx) {
      if (!decodeTile(l, tx, ty, tile)) return false;
      const cv::Rect tileRect(tx * l.tileW, ty * l.tileH, l.tileW, l.tileH);
      const cv::Rect overlap = tileRect & rect;
      tile(overlap - tileRect.tl()).copyTo(out(overlap - rect.tl()));
    }
  }
  return true;
}

}  // namespace wsi
