#include "core/io/TiffClaims.h"

#include <cstdarg>
#include <filesystem>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"

namespace wsi {
namespace {

int quietTiff(TIFF*, void*, const char*, const char*, va_list) { return 1; }

// Smallest bytes a directory spends per tile or strip: a 4-byte offset and a 2-byte count.
constexpr uint64_t kMinIndexBytesPerTile = 6;
constexpr int kMaxDirectories = 4096;

struct TiffCloser {
  TIFF* tif;
  ~TiffCloser() { TIFFClose(tif); }
};

}  // namespace

TIFF* openTiffQuietly(const std::string& path) {
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, quietTiff, nullptr);
  TIFFOpenOptionsSetWarningHandlerExtR(options, quietTiff, nullptr);
  TIFF* tif = TIFFOpenExt(path.c_str(), "r", options);
  TIFFOpenOptionsFree(options);
  return tif;
}

void checkTiffClaims(const std::string& path) {
  std::error_code ec;
  const uint64_t fileSize = std::filesystem::file_size(path, ec);
  if (ec) return;
  TIFF* tif = openTiffQuietly(path);
  if (!tif) return;
  const TiffCloser closer{tif};
  int dir = 0;
  do {
    const std::string where = "TIFF directory " + std::to_string(dir) + ": ";
    uint32_t w = 0, h = 0;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &h);
    if (w > kMaxSlideSide || h > kMaxSlideSide) {
      // Level 0 in the same words as OpenSlideSource's own size check.
      throw IoError(path, (dir == 0 ? std::string() : where) + "claimed size " + std::to_string(w) + " x " +
                              std::to_string(h) + " px is too large (at most " + std::to_string(kMaxSlideSide) +
                              " px per side)");
    }
    const bool tiled = TIFFIsTiled(tif);
    if (tiled) {
      uint32_t tw = 0, th = 0;
      TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw);
      TIFFGetField(tif, TIFFTAG_TILELENGTH, &th);
      if (int64_t(tw) * int64_t(th) > kMaxTilePixels) {
        throw IoError(path, where + "claims tiles of " + std::to_string(tw) + " x " + std::to_string(th) +
                                " px, too large for a slide tile (damaged file)");
      }
    }
    const uint64_t pieces = tiled ? TIFFNumberOfTiles(tif) : TIFFNumberOfStrips(tif);
    const char* piece = tiled ? "tile" : "strip";
    if (pieces > fileSize / kMinIndexBytesPerTile) {
      throw IoError(path, where + "claims " + std::to_string(pieces) + " " + piece + "s, more than a file of " +
                              std::to_string(fileSize) + " bytes can hold (damaged file)");
    }
    uint64_t* counts = nullptr;
    const ttag_t tag = tiled ? TIFFTAG_TILEBYTECOUNTS : TIFFTAG_STRIPBYTECOUNTS;
    if (pieces > 0 && TIFFGetField(tif, tag, &counts) == 1 && counts) {
      for (uint64_t i = 0; i < pieces; ++i) {
        if (counts[i] > fileSize) {
          throw IoError(path, where + piece + " " + std::to_string(i) + " claims " + std::to_string(counts[i]) +
                                  " bytes, more than the whole file (" + std::to_string(fileSize) +
                                  " bytes): damaged file");
        }
      }
    }
  } while (++dir < kMaxDirectories && TIFFReadDirectory(tif));
}

}  // namespace wsi
