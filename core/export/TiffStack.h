#pragma once
// A multi-page 8-bit TIFF written page by page and row band by row band (memory independent of
// the number of pages and of the page height), with the description Fiji/ImageJ or OME readers
// expect on the first page. Uncompressed or Deflate, BigTIFF when the data would pass 3.5 GB.
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "core/export/ExportParams.h"

namespace wsi {

struct TiffStackLayout {
  cv::Size size;                      // every page
  int channels = 3;                   // 3 = RGB, 1 = grey
  int pages = 1;                      // sections
  double pixelUmX = 0, pixelUmY = 0;  // µm per output px (0 = unknown: no physical sizes written)
  double spacingUm = 4;               // z distance of the sections
  StackFormat format = StackFormat::ImageJTiff;
  bool deflate = false;
  std::string name = "stack";  // the OME Image name
};

// ImageJ's description: "ImageJ=1.11a\nimages=N\nslices=N\nunit=micron\nspacing=Z\nloop=false\n".
std::string imagejDescription(const TiffStackLayout& layout);
// OME-XML (2016-06 schema) of one image: Pixels XYCZT with the sizes, physical sizes in µm and one
// TiffData per plane (IFD k = section k).
std::string omeXml(const TiffStackLayout& layout);

class TiffStackWriter {
 public:
  // Creates `path` (a ".part" file: the caller renames it); IoError naming `displayPath`.
  TiffStackWriter(const std::string& path, std::string displayPath, const TiffStackLayout& layout);
  ~TiffStackWriter();
  TiffStackWriter(const TiffStackWriter&) = delete;
  TiffStackWriter& operator=(const TiffStackWriter&) = delete;

  // Appends rows to the current page (a new page starts after the previous one got all its rows).
  // `band` must be layout.size.width wide, CV_8UC3 (RGB) or CV_8UC1 as the layout says.
  void writeRows(const cv::Mat& band);
  // Closes the file; IoError if a page is incomplete or the flush fails.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> m;
};

}  // namespace wsi
