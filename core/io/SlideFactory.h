#pragma once
#include <string>

#include "core/io/SlideSource.h"

namespace wsi {

// Opens any slide OpenSlide reads, or a plain PNG/JPEG/TIFF/BMP image. Throws IoError naming the
// file and the reason: missing, a directory, empty, not a slide, truncated, unsupported, too large
// (a claimed size beyond kMaxSlideSide per side, or a plain image beyond kMaxPlainPixels, is refused
// before any pixel buffer is allocated), or OpenSlide's own error string.
SlidePtr openSlide(const std::string& path);

constexpr int64_t kMaxSlideSide = 1'000'000 - 1;       // largest level-0 side we accept
constexpr int64_t kMaxPlainPixels = int64_t(1) << 30;  // plain images are decoded whole

}  // namespace wsi
