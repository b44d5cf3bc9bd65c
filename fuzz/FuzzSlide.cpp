// libFuzzer target: the slide factory (openSlide on a file holding the input) and a small read of
// level 0 and of the lowest level. Plain images whose header claims more than 4096² px are skipped:
// they are decoded whole by design (up to kMaxPlainPixels) and would only measure the allocator.
// Run with -rss_limit_mb / -malloc_limit_mb (scripts/ci-sanitize.sh uses 2048).
#include <algorithm>

#include "core/io/ImageSource.h"
#include "core/io/SlideFactory.h"
#include "fuzz/FuzzUtil.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = wsi::fuzz::scratchPath("slide.tif");
  wsi::fuzz::writeFile(path, data, size);
  try {
    const auto hdr = wsi::probeImageHeader(path);
    if (hdr && double(hdr->width) * double(hdr->height) > 4096.0 * 4096.0) return 0;
  } catch (const wsi::Error&) {
  }
  wsi::fuzz::expectOnlyWsiErrors("openSlide+readRegion", [&] {
    const wsi::SlidePtr s = wsi::openSlide(path);
    for (int level : {0, s->levelCount() - 1}) {
      const cv::Size sz = s->levelSize(level);
      const cv::Mat m = s->readRegion(level, cv::Rect(0, 0, std::min(64, sz.width), std::min(64, sz.height)));
      if (m.type() != CV_8UC3) throw std::runtime_error("readRegion returned a non-RGB image");
    }
  });
  return 0;
}
