// Header probes for plain images: size limits are checked before any decoding.
#include <tiffio.h>

#include <cstring>
#include <fstream>

#include "core/common/Error.h"
#include "core/io/ImageSource.h"
#include "core/io/OpenSlideSource.h"

namespace wsi {

namespace {

uint32_t be32(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}
uint16_t be16(const unsigned char* p) { return uint16_t(p[0] << 8 | p[1]); }
int32_t le32(const unsigned char* p) {
  return int32_t(uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24);
}

ImageHeader probeJpeg(const std::string& path, std::ifstream& in) {
  in.seekg(2);
  unsigned char b[9];
  while (in.read(reinterpret_cast<char*>(b), 1)) {
    if (b[0] != 0xFF) continue;  // tolerate garbage between segments
    int marker = 0xFF;
    while (marker == 0xFF && in.read(reinterpret_cast<char*>(b), 1)) marker = b[0];
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0xFF) continue;
    if (marker == 0xD9 || marker == 0xDA) break;  // end of image / start of scan before any SOF
    if (!in.read(reinterpret_cast<char*>(b), 2)) break;
    const int len = be16(b);
    if (len < 2) break;
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (!in.read(reinterpret_cast<char*>(b), 5)) break;
      return {"jpeg", be16(b + 3), be16(b + 1), 0};
    }
    in.seekg(len - 2, std::ios::cur);
  }
  throw IoError(path, "JPEG header has no frame size (truncated or damaged file)");
}

ImageHeader probeTiff(const std::string& path) {
  TIFF* tif = TIFFOpen(path.c_str(), "r");
  if (!tif) throw IoError(path, "cannot read the TIFF header (truncated or damaged file)");
  uint32_t w = 0, h = 0;
  TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &h);
  ImageHeader hdr{"tiff", w, h, 0};
  float xres = 0;
  uint16_t unit = 0;
  if (TIFFGetField(tif, TIFFTAG_XRESOLUTION, &xres) && TIFFGetField(tif, TIFFTAG_RESOLUTIONUNIT, &unit) && xres > 0) {
    if (unit == RESUNIT_CENTIMETER) hdr.mpp = 10000.0 / xres;
    if (unit == RESUNIT_INCH) hdr.mpp = 25400.0 / xres;
  }
  TIFFClose(tif);
  if (hdr.mpp < kMinPlausibleMpp || hdr.mpp > kMaxPlausibleMpp) hdr.mpp = 0;
  if (w == 0 || h == 0) throw IoError(path, "TIFF header has no image size (damaged file)");
  return hdr;
}

}  // namespace

bool jpegReachesEndMarker(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::streambuf* sb = in.rdbuf();
  if (!in || sb->sbumpc() != 0xFF || sb->sbumpc() != 0xD8) return false;
  constexpr int kEof = std::char_traits<char>::eof();
  for (int c = sb->sbumpc(); c != kEof; c = sb->sbumpc()) {
    if (c != 0xFF) continue;  // entropy-coded data, or garbage between segments
    int m = sb->sbumpc();
    while (m == 0xFF) m = sb->sbumpc();  // fill bytes
    if (m == kEof) return false;
    if (m == 0xD9) return true;
    if (m == 0x00 || (m >= 0xD0 && m <= 0xD7) || m == 0x01 || m == 0xD8) continue;  // stuffing, RSTn
    const int hi = sb->sbumpc(), lo = sb->sbumpc();
    if (hi == kEof || lo == kEof) return false;
    const long len = long(hi) << 8 | lo;
    // Skip the segment; after a scan header (SOS) its entropy-coded data follows, walked above.
    if (len < 2 || sb->pubseekoff(len - 2, std::ios::cur, std::ios::in) == std::streampos(-1)) return false;
  }
  return false;
}

std::optional<ImageHeader> probeImageHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, std::string("cannot read file: ") + std::strerror(errno));
  unsigned char b[32] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  const auto n = in.gcount();
  in.clear();
  if (n >= 24 && std::memcmp(b, "\x89PNG\r\n\x1a\n", 8) == 0) {
    if (std::memcmp(b + 12, "IHDR", 4) != 0) throw IoError(path, "PNG without IHDR header (damaged file)");
    return ImageHeader{"png", be32(b + 16), be32(b + 20), 0};
  }
  if (n >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return probeJpeg(path, in);
  if (n >= 4 && (std::memcmp(b, "II*\0", 4) == 0 || std::memcmp(b, "MM\0*", 4) == 0 ||
                 std::memcmp(b, "II+\0", 4) == 0 || std::memcmp(b, "MM\0+", 4) == 0)) {
    return probeTiff(path);
  }
  if (n >= 26 && b[0] == 'B' && b[1] == 'M') {
    const int64_t w = le32(b + 18), h = le32(b + 22);
    return ImageHeader{"bmp", w < 0 ? -w : w, h < 0 ? -h : h, 0};
  }
  return std::nullopt;
}

}  // namespace wsi
