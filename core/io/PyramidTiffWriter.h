#pragma once
// Writes a pyramidal, tiled, JPEG-compressed RGB TIFF that OpenSlide opens as "generic-tiff":
// level 0 in the first directory, each further directory half the size of the previous one, down
// to a level that fits in one tile. Rows arrive in bands from the top; lower levels are made by
// 2x2 averaging through temporary raw files, so memory stays at a few bands whatever the size.
// The file is written to "<path>.part" and renamed on finish(); a writer destroyed before finish()
// removes its partial file.
#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace wsi {

class PyramidTiffWriter {
 public:
  struct Options {
    int tileSize = 256;
    int jpegQuality = 90;
    double mpp = 0.0;         // microns per level-0 pixel; 0 = unknown (no resolution tags)
    std::string description;  // ImageDescription of level 0
  };

  PyramidTiffWriter(std::string path, int64_t width, int64_t height, const Options& options);
  ~PyramidTiffWriter();
  PyramidTiffWriter(const PyramidTiffWriter&) = delete;
  PyramidTiffWriter& operator=(const PyramidTiffWriter&) = delete;

  // Height of the bands writeBand expects (= tileSize); the last band may be shorter.
  int bandHeight() const;
  // The next band of level 0, RGB CV_8UC3, width() columns, bandHeight() rows (fewer for the last).
  void writeBand(const cv::Mat& rgb);
  // Writes the lower levels and renames the file into place. Throws IoError on failure.
  void finish();

  int64_t width() const;
  int64_t height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

// Convenience for small images held in memory (tests, plain-image conversion).
void writePyramidTiff(const std::string& path, const cv::Mat& rgb, const PyramidTiffWriter::Options& options);

}  // namespace wsi
