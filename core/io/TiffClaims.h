#pragma once
// Checks a TIFF's directories for claims that make OpenSlide 3.4 allocate beyond reason before it
// reads a byte. OpenSlide g_mallocs a tile's raw size as the file claims it (even while opening, to
// hash the smallest level), and GLib aborts the process when such an allocation fails; a damaged
// byte count of 4 GB therefore kills the application. Found by fuzz_slide.
#include <cstdint>
#include <string>

#include <tiffio.h>

namespace wsi {

constexpr int64_t kMaxTilePixels = int64_t(8192) * 8192;  // OpenSlide decodes a tile into 4 bytes per px

// Throws IoError naming the file and the directory when a directory claims a side beyond
// kMaxSlideSide, a tile beyond kMaxTilePixels, more tiles or strips than the file could index, or a
// tile or strip larger than the whole file. A file libtiff cannot open is left to the caller.
void checkTiffClaims(const std::string& path);

// libtiff handle with its error and warning messages dropped (vendor tags, damaged files: the
// caller reports what matters). Null when libtiff cannot open the file.
TIFF* openTiffQuietly(const std::string& path);

}  // namespace wsi
