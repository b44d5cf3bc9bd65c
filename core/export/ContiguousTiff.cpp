#include "core/export/ContiguousTiff.h"

#include <cmath>
#include <vector>

#include "core/common/Error.h"
#include "core/export/TiffStack.h"

namespace wsi {
namespace {

uint64_t pageBytes(const TiffStackLayout& l) { return uint64_t(l.size.width) * l.size.height * l.channels; }

// One IFD placed at file offset `at`, its out-of-line values right after the entries.
class Ifd {
 public:
  void entry(uint16_t tag, uint16_t type, uint32_t count, uint32_t value) {
    m_entries.push_back({tag, type, count, value, {}});
  }
  void extra(uint16_t tag, uint16_t type, uint32_t count, std::vector<uint8_t> bytes) {
    m_entries.push_back({tag, type, count, 0, std::move(bytes)});
  }
  // Serialises; `next` is the offset of the next IFD (0 = last).
  std::vector<uint8_t> bytes(uint32_t at, uint32_t next) const {
    std::vector<uint8_t> out;
    put16(out, uint16_t(m_entries.size()));
    uint32_t extraAt = at + 2 + 12 * uint32_t(m_entries.size()) + 4;
    std::vector<uint8_t> extras;
    for (const auto& e : m_entries) {
      put16(out, e.tag), put16(out, e.type), put32(out, e.count);
      if (e.data.empty()) {
        put32(out, e.value);
      } else {
        put32(out, extraAt + uint32_t(extras.size()));
        extras.insert(extras.end(), e.data.begin(), e.data.end());
        if (extras.size() % 2) extras.push_back(0);
      }
    }
    put32(out, next);
    out.insert(out.end(), extras.begin(), extras.end());
    return out;
  }
  static void put16(std::vector<uint8_t>& v, uint16_t x) { v.push_back(uint8_t(x)), v.push_back(uint8_t(x >> 8)); }
  static void put32(std::vector<uint8_t>& v, uint32_t x) {
    for (int i = 0; i < 4; ++i) v.push_back(uint8_t(x >> (8 * i)));
  }

 private:
  struct Entry {
    uint16_t tag, type;
    uint32_t count, value;
    std::vector<uint8_t> data;
  };
  std::vector<Entry> m_entries;  // added in ascending tag order
};

constexpr uint16_t kShort = 3, kLong = 4, kAscii = 2, kRational = 5;

std::vector<uint8_t> rational(double v) {
  std::vector<uint8_t> b;
  const double den = 1e6;
  Ifd::put32(b, uint32_t(std::lround(std::min(v * den, 4e9)))), Ifd::put32(b, uint32_t(den));
  return b;
}

Ifd pageIfd(const TiffStackLayout& l, uint32_t dataOffset, const std::string* description) {
  Ifd d;
  const bool rgb = l.channels == 3;
  d.entry(254, kLong, 1, 0);  // NewSubfileType
  d.entry(256, kLong, 1, uint32_t(l.size.width));
  d.entry(257, kLong, 1, uint32_t(l.size.height));
  if (rgb) d.extra(258, kShort, 3, {8, 0, 8, 0, 8, 0});
  else d.entry(258, kShort, 1, 8);
  d.entry(259, kShort, 1, 1);  // no compression
  d.entry(262, kShort, 1, rgb ? 2 : 1);
  if (description) {
    std::vector<uint8_t> text(description->begin(), description->end());
    text.push_back(0);
    const auto count = uint32_t(text.size());  // before the move (argument order is unspecified)
    d.extra(270, kAscii, count, std::move(text));
  }
  d.entry(273, kLong, 1, dataOffset);
  d.entry(277, kShort, 1, uint32_t(l.channels));
  d.entry(278, kLong, 1, uint32_t(l.size.height));
  d.entry(279, kLong, 1, uint32_t(pageBytes(l)));
  if (l.pixelUmX > 0 && l.pixelUmY > 0) {
    d.extra(282, kRational, 1, rational(1.0 / l.pixelUmX));
    d.extra(283, kRational, 1, rational(1.0 / l.pixelUmY));
  }
  d.entry(284, kShort, 1, 1);                                        // chunky
  if (l.pixelUmX > 0 && l.pixelUmY > 0) d.entry(296, kShort, 1, 1);  // ResolutionUnit NONE (ImageJ)
  return d;
}

}  // namespace

bool ContiguousTiff::fits(const TiffStackLayout& l) { return double(pageBytes(l)) * l.pages + 1e6 < 4.0e9; }

ContiguousTiff::ContiguousTiff(const std::string& path, const std::string& displayPath, const TiffStackLayout& layout,
                               std::string description)
    : m_display(displayPath), m_description(std::move(description)), m_layout(layout) {
  m_file = std::fopen(path.c_str(), "wb");
  if (!m_file) fail("cannot create file");
  const uint64_t end = 8 + pageBytes(layout) * uint64_t(layout.pages);
  std::vector<uint8_t> header = {'I', 'I', 42, 0};
  Ifd::put32(header, uint32_t(end + (end % 2)));
  if (std::fwrite(header.data(), 1, header.size(), m_file) != header.size()) fail("write failed (disk full?)");
}

ContiguousTiff::~ContiguousTiff() {
  if (m_file) std::fclose(m_file);
}

void ContiguousTiff::fail(const std::string& what) { throw IoError(m_display, what); }

void ContiguousTiff::writeRow(const uchar* row) {
  const size_t n = size_t(m_layout.size.width) * m_layout.channels;
  if (std::fwrite(row, 1, n, m_file) != n) fail("write failed (disk full?)");
  ++m_rowsWritten;
}

void ContiguousTiff::close() {
  const TiffStackLayout& l = m_layout;
  if (m_rowsWritten != uint64_t(l.size.height) * l.pages) fail("incomplete stack: not every page was written");
  uint64_t at = 8 + pageBytes(l) * uint64_t(l.pages);
  if (at % 2 && std::fputc(0, m_file) == EOF) fail("write failed (disk full?)");
  at += at % 2;
  for (int k = 0; k < l.pages; ++k) {
    const Ifd ifd = pageIfd(l, uint32_t(8 + pageBytes(l) * uint64_t(k)), k == 0 ? &m_description : nullptr);
    const size_t size = ifd.bytes(uint32_t(at), 0).size();
    const uint64_t next = k + 1 < l.pages ? at + size + (size % 2) : 0;
    std::vector<uint8_t> b = ifd.bytes(uint32_t(at), uint32_t(next));
    if (b.size() % 2) b.push_back(0);
    if (std::fwrite(b.data(), 1, b.size(), m_file) != b.size()) fail("write failed (disk full?)");
    at += b.size();
  }
  std::FILE* f = m_file;
  m_file = nullptr;
  if (std::fclose(f) != 0) fail("write failed (disk full?)");
}

}  // namespace wsi
