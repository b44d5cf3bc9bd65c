#include "core/export/TiffStack.h"

#include <tiffio.h>

#include <cstdio>
#include <sstream>

#include "core/common/Error.h"
#include "core/export/ContiguousTiff.h"

namespace wsi {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

bool hasPhysical(const TiffStackLayout& l) { return l.pixelUmX > 0 && l.pixelUmY > 0; }

}  // namespace

std::string imagejDescription(const TiffStackLayout& l) {
  std::ostringstream s;
  s << "ImageJ=1.11a\nimages=" << l.pages << "\nslices=" << l.pages << "\n";
  if (hasPhysical(l)) s << "unit=micron\n";
  s << "spacing=" << number(l.spacingUm) << "\nloop=false\n";
  return s.str();
}

std::string omeXml(const TiffStackLayout& l) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<OME xmlns=\"http://www.openmicroscopy.org/Schemas/OME/2016-06\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:schemaLocation=\"http://www.openmicroscopy.org/Schemas/OME/2016-06 "
       "http://www.openmicroscopy.org/Schemas/OME/2016-06/ome.xsd\" Creator=\"WSIStack " WSI_VERSION "\">\n"
    << "  <Image ID=\"Image:0\" Name=\"" << xmlEscape(l.name) << "\">\n"
    << "    <Pixels ID=\"Pixels:0\" DimensionOrder=\"XYCZT\" Type=\"uint8\" SizeX=\"" << l.size.width << "\" SizeY=\""
    << l.size.height << "\" SizeC=\"" << l.channels << "\" SizeZ=\"" << l.pages << "\" SizeT=\"1\"";
  if (hasPhysical(l))
    s << " PhysicalSizeX=\"" << number(l.pixelUmX) << "\" PhysicalSizeXUnit=\"µm\" PhysicalSizeY=\""
      << number(l.pixelUmY) << "\" PhysicalSizeYUnit=\"µm\"";
  s << " PhysicalSizeZ=\"" << number(l.spacingUm) << "\" PhysicalSizeZUnit=\"µm\""
    << (l.channels > 1 ? " Interleaved=\"true\"" : "") << ">\n"
    << "      <Channel ID=\"Channel:0:0\" SamplesPerPixel=\"" << l.channels << "\"/>\n";
  for (int z = 0; z < l.pages; ++z)
    s << "      <TiffData IFD=\"" << z << "\" FirstC=\"0\" FirstZ=\"" << z << "\" FirstT=\"0\" PlaneCount=\"1\"/>\n";
  s << "    </Pixels>\n  </Image>\n</OME>\n";
  return s.str();
}

struct TiffStackWriter::Impl {
  std::string display;
  TiffStackLayout layout;
  TIFF* tif = nullptr;
  std::unique_ptr<ContiguousTiff> contiguous;  // ImageJ, uncompressed, < 4 GB
  int page = 0, row = 0;                       // current page, rows written in it

  [[noreturn]] void fail(const std::string& what) { throw IoError(display, what); }

  void setupPage() {
    const TiffStackLayout& l = layout;
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, uint32_t(l.size.width));
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, uint32_t(l.size.height));
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, l.channels);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, l.channels == 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, l.deflate ? COMPRESSION_ADOBE_DEFLATE : COMPRESSION_NONE);
    const uint32_t rowBytes = uint32_t(l.size.width * l.channels);
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, std::max<uint32_t>(1, (256u << 10) / std::max<uint32_t>(1, rowBytes)));
    TIFFSetField(tif, TIFFTAG_SOFTWARE, "WSIStack " WSI_VERSION);
    if (l.pages > 1) {
      TIFFSetField(tif, TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
      TIFFSetField(tif, TIFFTAG_PAGENUMBER, uint16_t(page), uint16_t(l.pages));
    }
    if (page == 0) {
      const std::string d = l.format == StackFormat::OmeTiff ? omeXml(l) : imagejDescription(l);
      TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, d.c_str());
    }
    if (hasPhysical(l)) {
      // ImageJ's convention: pixels per unit with ResolutionUnit NONE, the unit in the description.
      // OME readers take the sizes from the XML; there the tags say pixels per cm (TIFF's own unit).
      const bool cm = l.format == StackFormat::OmeTiff;
      TIFFSetField(tif, TIFFTAG_XRESOLUTION, float((cm ? 1e4 : 1.0) / l.pixelUmX));
      TIFFSetField(tif, TIFFTAG_YRESOLUTION, float((cm ? 1e4 : 1.0) / l.pixelUmY));
      TIFFSetField(tif, TIFFTAG_RESOLUTIONUNIT, cm ? RESUNIT_CENTIMETER : RESUNIT_NONE);
    }
  }
};

TiffStackWriter::TiffStackWriter(const std::string& path, std::string displayPath, const TiffStackLayout& layout)
    : m(std::make_unique<Impl>()) {
  m->display = std::move(displayPath);
  m->layout = layout;
  if (layout.size.width < 1 || layout.size.height < 1 || layout.pages < 1 ||
      (layout.channels != 1 && layout.channels != 3))
    throw UsageError(m->display, "bad stack layout");
  if (layout.format == StackFormat::ImageJTiff && !layout.deflate && ContiguousTiff::fits(layout)) {
    m->contiguous = std::make_unique<ContiguousTiff>(path, m->display, m->layout, imagejDescription(layout));
    return;
  }
  const double bytes = double(layout.size.area()) * layout.channels * layout.pages;
  m->tif = TIFFOpen(path.c_str(), bytes > 3.5e9 ? "w8" : "w");
  if (!m->tif) m->fail("cannot create file");
}

TiffStackWriter::~TiffStackWriter() {
  if (m->tif) TIFFClose(m->tif);
}

void TiffStackWriter::writeRows(const cv::Mat& band) {
  const TiffStackLayout& l = m->layout;
  if (band.cols != l.size.width || band.channels() != l.channels || band.depth() != CV_8U)
    throw UsageError(m->display, "band does not match the stack layout");
  if (m->page >= l.pages) m->fail("more rows than the stack has pages");
  for (int r = 0; r < band.rows; ++r) {
    if (m->contiguous) {
      m->contiguous->writeRow(band.ptr(r));
      if (++m->row == l.size.height) m->row = 0, ++m->page;
      if (m->page == l.pages && r + 1 < band.rows) m->fail("more rows than the stack has pages");
      continue;
    }
    if (m->row == 0) m->setupPage();
    if (TIFFWriteScanline(m->tif, const_cast<uchar*>(band.ptr(r)), uint32_t(m->row), 0) < 0)
      m->fail("writing page " + std::to_string(m->page + 1) + " failed (disk full?)");
    if (++m->row == l.size.height) {
      if (!TIFFWriteDirectory(m->tif)) m->fail("writing a TIFF directory failed (disk full?)");
      m->row = 0;
      if (++m->page == l.pages && r + 1 < band.rows) m->fail("more rows than the stack has pages");
    }
  }
}

void TiffStackWriter::close() {
  if (m->page != m->layout.pages || m->row != 0) m->fail("incomplete stack: not every page was written");
  if (m->contiguous) {
    m->contiguous->close();
    m->contiguous.reset();
    return;
  }
  TIFF* t = m->tif;
  m->tif = nullptr;
  const bool flushed = TIFFFlush(t) != 0;
  TIFFClose(t);
  if (!flushed) m->fail("flushing the file failed (disk full?)");
}

}  // namespace wsi
