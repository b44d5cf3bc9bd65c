#pragma once
// An uncompressed classic TIFF whose pages' pixels are stored contiguously (page k at 8 + k·page
// bytes), the IFDs after the data. ImageJ reads an uncompressed file with "images=N" in its
// description as ONE block of N contiguous images (it ignores the later IFDs), which libtiff's
// interleaved layout (data, IFD, data, IFD…) would break; this is the layout ImageJ itself writes.
#include <cstdio>
#include <string>

#include <opencv2/core.hpp>

namespace wsi {

struct TiffStackLayout;

class ContiguousTiff {
 public:
  // Fits when the whole file stays below 4 GB (classic TIFF offsets).
  static bool fits(const TiffStackLayout& layout);
  ContiguousTiff(const std::string& path, const std::string& displayPath, const TiffStackLayout& layout,
                 std::string description);
  ~ContiguousTiff();
  ContiguousTiff(const ContiguousTiff&) = delete;
  ContiguousTiff& operator=(const ContiguousTiff&) = delete;

  void writeRow(const uchar* row);  // rows of every page in order
  void close();                     // writes the IFDs; IoError on a short write

 private:
  void fail(const std::string& what);

  std::string m_display, m_description;
  const TiffStackLayout& m_layout;
  std::FILE* m_file = nullptr;
  uint64_t m_rowsWritten = 0;
};

}  // namespace wsi
