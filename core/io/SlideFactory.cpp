#include "core/io/SlideFactory.h"

#include <openslide.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/common/Error.h"
#include "core/io/ImageSource.h"
#include "core/io/OpenSlideSource.h"

namespace wsi {

namespace {

namespace fs = std::filesystem;

// Missing, directory, empty, unreadable: a clear reason before any library sees the file.
void checkReadableFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    if (ec && ec != std::errc::no_such_file_or_directory) throw IoError(path, "cannot access file: " + ec.message());
    throw IoError(path, "file not found");
  }
  if (fs::is_directory(st)) throw IoError(path, "is a directory, not a slide file");
  if (!fs::is_regular_file(st)) throw IoError(path, "not a regular file");
  const auto size = fs::file_size(path, ec);
  if (!ec && size == 0) throw IoError(path, "file is empty (0 bytes)");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw IoError(path, std::string("cannot read file: ") + std::strerror(errno));
  std::fclose(f);
}

}  // namespace

SlidePtr openSlide(const std::string& path) {
  checkReadableFile(path);
  if (openslide_detect_vendor(path.c_str()) != nullptr) return std::make_shared<OpenSlideSource>(path);
  if (probeImageHeader(path)) return std::make_shared<ImageSource>(path);
  throw IoError(path, "not a slide or image (unrecognised format)");
}

}  // namespace wsi
