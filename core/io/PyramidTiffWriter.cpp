#include "core/io/PyramidTiffWriter.h"

#include <tiffio.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {

namespace {

struct LevelDims {
  int64_t width;
  int64_t height;
};

// Borders are replicated from the band's own pixels: a band is often a part of a bigger buffer
// (the last, shorter band of a level; a caller's image), and copyMakeBorder would otherwise fill the
// border with the buffer's pixels beyond the band — other rows, or memory never written.
constexpr int kReplicateOwn = cv::BORDER_REPLICATE | cv::BORDER_ISOLATED;

// Exact 2x2 average (the last odd row/column is replicated first).
cv::Mat halve(const cv::Mat& band) {
  cv::Mat src = band;
  if (band.cols % 2 || band.rows % 2) {
    cv::copyMakeBorder(band, src, 0, band.rows % 2, 0, band.cols % 2, kReplicateOwn);
  }
  cv::Mat half;
  cv::resize(src, half, cv::Size(src.cols / 2, src.rows / 2), 0, 0, cv::INTER_AREA);
  return half;
}

}  // namespace

struct PyramidTiffWriter::Impl {
  std::string path, partPath;
  Options opt;
  std::vector<LevelDims> levels;
  TIFF* tif = nullptr;
  std::FILE* nextRaw = nullptr;  // the level below the one being written, as raw RGB rows
  int64_t rowsDone = 0;          // rows of level 0 received
  bool finished = false;

  std::string rawPath(size_t level) const { return partPath + ".L" + std::to_string(level) + ".raw"; }

  void fail(const std::string& what) { throw IoError(path, what); }

  void setupDirectory(size_t k) {
    const LevelDims d = levels[k];
    const int ts = opt.tileSize;
    TIFFSetField(tif, TIFFTAG_SUBFILETYPE, k == 0 ? 0 : FILETYPE_REDUCEDIMAGE);
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, uint32_t(d.width));
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, uint32_t(d.height));
    TIFFSetField(tif, TIFFTAG_TILEWIDTH, uint32_t(ts));
    TIFFSetField(tif, TIFFTAG_TILELENGTH, uint32_t(ts));
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 3);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_JPEG);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_YCBCR);
    TIFFSetField(tif, TIFFTAG_YCBCRSUBSAMPLING, 2, 2);
    TIFFSetField(tif, TIFFTAG_SOFTWARE, "WSIStack " WSI_VERSION);
    if (k == 0 && !opt.description.empty()) TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, opt.description.c_str());
    if (opt.mpp > 0) {
      const double ds = 0.5 * (double(levels[0].width) / d.width + double(levels[0].height) / d.height);
      const auto res = float(10000.0 / (opt.mpp * ds));
      TIFFSetField(tif, TIFFTAG_XRESOLUTION, res);
      TIFFSetField(tif, TIFFTAG_YRESOLUTION, res);
      TIFFSetField(tif, TIFFTAG_RESOLUTIONUNIT, RESUNIT_CENTIMETER);
    }
  }

  // One row of tiles starting at row `y`; band has the level's full width. Tiles are JPEG-encoded
  // in parallel as complete JPEG streams (YCbCr 4:2:0, as the directory's tags say) and written raw.
  void writeTileRow(const cv::Mat& band, int64_t y) {
    const int ts = opt.tileSize;
    const int n = (band.cols + ts - 1) / ts;
    std::vector<std::vector<uchar>> jpegs(static_cast<size_t>(n));
    const std::vector<int> params = {cv::IMWRITE_JPEG_QUALITY, opt.jpegQuality};
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& range) {
      cv::Mat padded, bgr;
      for (int i = range.start; i < range.end; ++i) {
        const int x = i * ts, w = std::min(ts, band.cols - x);
        const cv::Mat part = band(cv::Rect(x, 0, w, band.rows));
        cv::copyMakeBorder(part, padded, 0, ts - band.rows, 0, ts - w, kReplicateOwn);
        cv::cvtColor(padded, bgr, cv::COLOR_RGB2BGR);
        cv::imencode(".jpg", bgr, jpegs[size_t(i)], params);
      }
    });
    for (int i = 0; i < n; ++i) {
      const ttile_t index = TIFFComputeTile(tif, uint32_t(i * ts), uint32_t(y), 0, 0);
      std::vector<uchar>& j = jpegs[size_t(i)];
      if (j.empty() || TIFFWriteRawTile(tif, index, j.data(), tmsize_t(j.size())) < 0) {
        fail("writing a tile failed (disk full?)");
      }
    }
  }

  void appendHalf(const cv::Mat& band) {
    if (!nextRaw) return;
    const cv::Mat half = halve(band);
    for (int r = 0; r < half.rows; ++r) {
      if (std::fwrite(half.ptr(r), 3, size_t(half.cols), nextRaw) != size_t(half.cols)) {
        fail("writing a temporary file failed (disk full?)");
      }
    }
  }

  void openNextRaw(size_t k) {
    if (k + 1 >= levels.size()) return;
    nextRaw = std::fopen(rawPath(k + 1).c_str(), "wb");
    if (!nextRaw) fail("cannot create temporary file " + rawPath(k + 1));
  }

  void closeNextRaw() {
    if (nextRaw && std::fclose(nextRaw) != 0) {
      nextRaw = nullptr;
      fail("writing a temporary file failed (disk full?)");
    }
    nextRaw = nullptr;
  }

  void endDirectory() {
    if (!TIFFWriteDirectory(tif)) fail("writing a TIFF directory failed");
  }

  void writeLevelFromRaw(size_t k) {
    std::FILE* in = std::fopen(rawPath(k).c_str(), "rb");
    if (!in) fail("cannot reopen temporary file " + rawPath(k));
    const LevelDims d = levels[k];
    setupDirectory(k);
    openNextRaw(k);
    cv::Mat band(opt.tileSize, int(d.width), CV_8UC3);
    for (int64_t y = 0; y < d.height; y += opt.tileSize) {
      const int rows = int(std::min<int64_t>(opt.tileSize, d.height - y));
      cv::Mat b = band.rowRange(0, rows);
      if (std::fread(b.data, 3 * size_t(d.width), size_t(rows), in) != size_t(rows)) {
        std::fclose(in);
        fail("reading a temporary file failed");
      }
      writeTileRow(b, y);
      appendHalf(b);
    }
    std::fclose(in);
    std::remove(rawPath(k).c_str());
    closeNextRaw();
    endDirectory();
  }

  void cleanup() {
    if (nextRaw) std::fclose(nextRaw);
    nextRaw = nullptr;
    if (tif) TIFFClose(tif);
    tif = nullptr;
    for (size_t k = 1; k < levels.size(); ++k) std::remove(rawPath(k).c_str());
    std::remove(partPath.c_str());
  }
};

PyramidTiffWriter::PyramidTiffWriter(std::string path, int64_t width, int64_t height, const Options& options)
    : m_impl(std::make_unique<Impl>()) {
  Impl& m = *m_impl;
  m.path = std::move(path);
  m.partPath = m.path + ".part";
  m.opt = options;
  if (width <= 0 || height <= 0 || width > 0xFFFFFFF0LL || height > 0xFFFFFFF0LL) {
    throw UsageError(m.path, "bad pyramid size " + std::to_string(width) + " x " + std::to_string(height));
  }
  if (options.tileSize < 16 || options.tileSize % 16 != 0 || options.tileSize > 4096) {
    throw UsageError(m.path, "tile size must be a multiple of 16 between 16 and 4096");
  }
  if (options.jpegQuality < 1 || options.jpegQuality > 100) throw UsageError(m.path, "JPEG quality must be 1..100");
  LevelDims d{width, height};
  m.levels.push_back(d);
  while (d.width > options.tileSize || d.height > options.tileSize) {
    d = {(d.width + 1) / 2, (d.height + 1) / 2};
    m.levels.push_back(d);
  }
  const bool big = double(width) * double(height) * 3.0 * 4.0 / 3.0 > 2.0e9;
  m.tif = TIFFOpen(m.partPath.c_str(), big ? "w8" : "w");
  if (!m.tif) throw IoError(m.path, "cannot create " + m.partPath);
  try {
    m.setupDirectory(0);
    m.openNextRaw(0);
  } catch (...) {
    m.cleanup();
    throw;
  }
}

PyramidTiffWriter::~PyramidTiffWriter() {
  if (m_impl && !m_impl->finished) m_impl->cleanup();
}

int PyramidTiffWriter::bandHeight() const { return m_impl->opt.tileSize; }
int64_t PyramidTiffWriter::width() const { return m_impl->levels[0].width; }
int64_t PyramidTiffWriter::height() const { return m_impl->levels[0].height; }

void PyramidTiffWriter::writeBand(const cv::Mat& rgb) {
  Impl& m = *m_impl;
  if (m.finished || !m.tif) throw UsageError(m.path, "writeBand after finish()");
  const int64_t expected = std::min<int64_t>(m.opt.tileSize, height() - m.rowsDone);
  if (expected <= 0) throw UsageError(m.path, "more rows than the image height");
  if (rgb.type() != CV_8UC3 || rgb.cols != width() || rgb.rows != expected) {
    throw UsageError(m.path, "band must be CV_8UC3, " + std::to_string(width()) + " x " + std::to_string(expected));
  }
  m.writeTileRow(rgb, m.rowsDone);
  m.appendHalf(rgb);
  m.rowsDone += rgb.rows;
}

void PyramidTiffWriter::finish() {
  Impl& m = *m_impl;
  if (m.finished) return;
  if (!m.tif) throw UsageError(m.path, "finish() after a failed write");
  if (m.rowsDone != height()) {
    throw UsageError(m.path,
                     "finish() after " + std::to_string(m.rowsDone) + " of " + std::to_string(height()) + " rows");
  }
  m.closeNextRaw();
  m.endDirectory();
  for (size_t k = 1; k < m.levels.size(); ++k) m.writeLevelFromRaw(k);
  TIFF* tif = m.tif;
  m.tif = nullptr;
  TIFFClose(tif);
  std::error_code ec;
  std::filesystem::rename(m.partPath, m.path, ec);
  if (ec) throw IoError(m.path, "cannot rename " + m.partPath + ": " + ec.message());
  m.finished = true;
}

void writePyramidTiff(const std::string& path, const cv::Mat& rgb, const PyramidTiffWriter::Options& options) {
  if (rgb.empty() || rgb.type() != CV_8UC3) throw UsageError(path, "writePyramidTiff needs a CV_8UC3 image");
  PyramidTiffWriter writer(path, rgb.cols, rgb.rows, options);
  for (int y = 0; y < rgb.rows; y += writer.bandHeight()) {
    writer.writeBand(rgb.rowRange(y, std::min(rgb.rows, y + writer.bandHeight())));
  }
  writer.finish();
}

}  // namespace wsi
