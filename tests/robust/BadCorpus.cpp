// Writes the bad-input corpus (see BadCorpus.h). Layout under the root:
//   tiny/            a generated tiny stack (4 x 1024², masks, ground truth): the valid base
//   slides/          single files: empty, truncated, bit-flipped, huge claims, wrong extensions,
//                    a folder named like a slide, an unreadable file, an all-white slide
//   stacks/<case>/   stacks: one section, very different sizes, a white section, a white
//                    reference, a damaged middle section, a folder named like a slide
//   json/            params, transforms and project files: valid ones and damaged copies, and
//                    implausible matrices (BadResults.h), also as registration folders reg-<case>/
//   paths/           the tiny stack under a path with spaces and one with non-UTF-8 bytes
//   eval/            the tiny stack with a wrong-size and an empty lumen mask (evaluation)
//   masks/<case>/    lumen mask folders for import (core/lumen/MaskImport.h) onto json/reg-valid
//   maskfolders/<case>/  mask folders as `lumen` writes them, valid and with absurd numbers
#include "tests/robust/BadCorpus.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <tiffio.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Json.h"
#include "core/io/PyramidTiffWriter.h"
#include "core/io/SlideFactory.h"
#include "core/project/Project.h"
#include "core/register/RegistrationIo.h"
#include "core/synth/StackGenerator.h"
#include "tests/robust/BadResults.h"

namespace wsi::robust {
namespace fs = std::filesystem;

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

bool permissionsIgnored(const std::string& probeDir) {
  const std::string p = probeDir + "/.perm-probe-" + std::to_string(::getpid());
  writeBytes(p, "x");
  ::chmod(p.c_str(), 0);
  const bool readable = ::access(p.c_str(), R_OK) == 0;
  fs::remove(p);
  return readable;
}

namespace {

std::string replaceFirst(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("corpus: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

// Flips one bit in `count` positions between `from` and `to` (fractions of the size), seeded.
std::string bitFlipped(std::string bytes, double from, double to, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pos(size_t(from * double(bytes.size())), size_t(to * double(bytes.size())) - 1);
  for (int i = 0; i < count; ++i) bytes[pos(rng)] ^= char(1 << (i % 8));
  return bytes;
}

// Sets the first value of `tag` in the first directory of a classic little-endian TIFF (what
// libtiff writes here): inline for one SHORT or LONG, else the first element of the array.
std::string withFirstTiffValue(std::string tif, uint16_t tag, uint32_t value) {
  auto u16 = [&](size_t at) { return uint16_t(uint8_t(tif.at(at)) | uint8_t(tif.at(at + 1)) << 8); };
  auto u32 = [&](size_t at) { return uint32_t(u16(at)) | uint32_t(u16(at + 2)) << 16; };
  if (tif.compare(0, 4, std::string("II*\0", 4)) != 0) throw std::runtime_error("corpus: not a classic LE TIFF");
  const size_t ifd = u32(4);
  for (size_t e = ifd + 2; e < ifd + 2 + 12 * size_t(u16(ifd)); e += 12) {
    if (u16(e) != tag) continue;
    const uint16_t type = u16(e + 2);
    const uint32_t count = u32(e + 4);
    const size_t size = type == 3 ? 2 : 4;
    if (type != 3 && type != 4) throw std::runtime_error("corpus: unexpected TIFF tag type");
    size_t at = count * size <= 4 ? e + 8 : u32(e + 8);
    for (size_t b = 0; b < size; ++b) tif.at(at + b) = char(value >> (8 * b));
    return tif;
  }
  throw std::runtime_error("corpus: TIFF tag " + std::to_string(tag) + " not found");
}

uint32_t crc32(const std::string& data) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string be32(uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

// A PNG header (IHDR) claiming w x h RGB pixels, with no image data.
std::string pngClaiming(uint32_t w, uint32_t h) {
  const std::string ihdr = "IHDR" + be32(w) + be32(h) + std::string("\x08\x02\x00\x00\x00", 5);
  const std::string iend = "IEND";
  return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(crc32(ihdr)) + be32(0) + iend + be32(crc32(iend));
}

// A TIFF directory claiming w x h RGB pixels with a few bytes of raw data in the first tile or
// strip (the other offsets are zero): a valid header, no pixels behind it.
void tiffClaiming(const std::string& path, uint32_t w, uint32_t h, uint32_t tile) {
  TIFF* t = TIFFOpen(path.c_str(), "w");
  if (!t) throw std::runtime_error("cannot write " + path);
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, w);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, h);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 3);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_NONE);
  char bytes[64] = {};
  if (tile > 0) {
    TIFFSetField(t, TIFFTAG_TILEWIDTH, tile);
    TIFFSetField(t, TIFFTAG_TILELENGTH, tile);
    TIFFWriteRawTile(t, 0, bytes, sizeof bytes);
  } else {
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 1024);
    TIFFWriteRawStrip(t, 0, bytes, sizeof bytes);
  }
  TIFFWriteDirectory(t);
  TIFFClose(t);
}

cv::Mat readWhole(const std::string& slidePath) {
  const SlidePtr s = openSlide(slidePath);
  const cv::Size sz = s->levelSize(0);
  return s->readRegion(0, cv::Rect(0, 0, sz.width, sz.height));
}

void writeResized(const std::string& from, const std::string& to, int side) {
  cv::Mat rgb = readWhole(from), out;
  cv::resize(rgb, out, cv::Size(side, side), 0, 0, side < rgb.cols ? cv::INTER_AREA : cv::INTER_LINEAR);
  writePyramidTiff(to, out, {});
}

void writeImage(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(path, bgr)) throw std::runtime_error("cannot write " + path);
}

void copyStack(const fs::path& tiny, const fs::path& dir, const std::vector<std::string>& names) {
  fs::create_directories(dir);
  for (const auto& n : names) fs::copy_file(tiny / n, dir / n);
}

void makeSlides(const fs::path& tiny, const fs::path& d) {
  fs::create_directories(d);
  const std::string tif = readBytes((tiny / "section-01.tif").string());
  writeBytes((d / "empty.tif").string(), "");
  writeBytes((d / "empty.png").string(), "");
  writeBytes((d / "truncated-header.tif").string(), tif.substr(0, 200));
  writeBytes((d / "truncated.tif").string(), tif.substr(0, 20000));
  writeBytes((d / "truncated-half.tif").string(), tif.substr(0, tif.size() / 2));
  std::string header = tif;
  header[6] ^= 0x10;  // the first IFD offset now points 1 MB beyond the file
  writeBytes((d / "bitflip-header.tif").string(), header);
  writeBytes((d / "bitflip-tiles.tif").string(), bitFlipped(tif, 0.02, 0.98, 64, 1));
  const cv::Mat tissue = renderSynthRegion(synthPreset("tiny"), 0, cv::Rect(256, 256, 512, 512));
  writeImage((d / "tissue.png").string(), tissue);
  writeImage((d / "tissue.jpg").string(), tissue);
  for (const char* ext : {"png", "jpg"}) {
    const std::string img = readBytes((d / (std::string("tissue.") + ext)).string());
    writeBytes((d / (std::string("truncated.") + ext)).string(), img.substr(0, img.size() / 2));
    writeBytes((d / (std::string("bitflip.") + ext)).string(), bitFlipped(img, 0.1, 0.98, 32, 2));
  }
  tiffClaiming((d / "huge-tiled.tif").string(), 1'000'000, 1'000'000, 65536);
  tiffClaiming((d / "huge-strip.tif").string(), 1'000'000, 1'000'000, 0);
  tiffClaiming((d / "nearlimit-tiled.tif").string(), 999'999, 999'999, 4096);  // accepted size, no data
  tiffClaiming((d / "tile-huge.tif").string(), 100'000, 100'000, 16384);
  const std::string nearLimit = readBytes((d / "nearlimit-tiled.tif").string());
  // 16 px tiles over 999999² px: 3.9e9 tiles claimed by a 480 kB file
  writeBytes((d / "tiles-many.tif").string(),
             withFirstTiffValue(withFirstTiffValue(nearLimit, TIFFTAG_TILEWIDTH, 16), TIFFTAG_TILELENGTH, 16));
  writeBytes((d / "huge.png").string(), pngClaiming(1'000'000, 1'000'000));
  fs::copy_file(tiny / "section-01.tif", d / "tiff-named.png");
  fs::copy_file(d / "tissue.png", d / "png-named.tif");
  writeBytes((d / "text.svs").string(), "hello, not a slide\n");
  std::string noise(4096, '\0');
  std::mt19937 rng(3);
  for (char& c : noise) c = char(rng());
  writeBytes((d / "random.ndpi").string(), noise);
  fs::create_directories(d / "folder.svs");
  fs::copy_file(tiny / "section-02.tif", d / "unreadable.tif");
  ::chmod((d / "unreadable.tif").c_str(), 0);
  writePyramidTiff((d / "white.tif").string(), cv::Mat(1024, 1024, CV_8UC3, cv::Scalar::all(255)), {});
  // A 4 GB tile byte count (fuzz_slide): OpenSlide would g_malloc it, and GLib aborts on failure.
  writeBytes((d / "tilebytes-huge.tif").string(),
             withFirstTiffValue(readBytes((d / "white.tif").string()), TIFFTAG_TILEBYTECOUNTS, 0xFFFFF98Du));
}

void makeStacks(const fs::path& tiny, const fs::path& slides, const fs::path& d) {
  copyStack(tiny, d / "one", {"section-01.tif"});
  copyStack(tiny, d / "sizes", {"section-01.tif"});
  writeResized((tiny / "section-02.tif").string(), (d / "sizes/section-02.tif").string(), 384);
  writeResized((tiny / "section-03.tif").string(), (d / "sizes/section-03.tif").string(), 3072);
  copyStack(tiny, d / "notissue", {"section-01.tif", "section-03.tif"});
  fs::copy_file(slides / "white.tif", d / "notissue/section-02.tif");
  copyStack(tiny, d / "whiteref", {"section-02.tif"});
  fs::copy_file(slides / "white.tif", d / "whiteref/section-01.tif");
  copyStack(tiny, d / "badmiddle", {"section-01.tif", "section-03.tif"});
  fs::copy_file(slides / "truncated.tif", d / "badmiddle/section-02.tif");
  copyStack(tiny, d / "withdir", {"section-01.tif", "section-03.tif"});
  fs::create_directories(d / "withdir/section-02.tif");
}

void makeParams(const fs::path& d) {
  Json p = Json(RegistrationParams{});
  p["regional"]["distancePenalty"] = 0.0012345;  // a valid value, easy to find in the text
  const std::string text = p.dump(2);
  writeBytes((d / "params-valid.json").string(), text);
  writeBytes((d / "params-inf.json").string(), replaceFirst(text, "0.0012345", "1e999"));
  writeBytes((d / "params-nan.json").string(), replaceFirst(text, "0.0012345", "NaN"));
  writeBytes((d / "params-string.json").string(), replaceFirst(text, "0.0012345", "\"small\""));
  writeBytes((d / "params-levels0.json").string(), R"({"regional": {"levels": 0}})");
  writeBytes((d / "params-typo.json").string(), R"({"regionl": {"levels": 2}})");
  writeBytes((d / "params-truncated.json").string(), text.substr(0, text.size() / 2));
  writeBytes((d / "params-empty.json").string(), "");
  writeBytes((d / "params-array.json").string(), "[1, 2, 3]");
}

// A real whole-tissue registration of two tiny sections: transforms.json and a project.
void makeRegistrationJson(const fs::path& tiny, const fs::path& d) {
  const std::vector<std::string> files = {(tiny / "section-01.tif").string(), (tiny / "section-02.tif").string()};
  RegistrationParams params;
  params.regionalEnabled = false;
  const std::vector<RoiSpec> rois = {{"v1", cv::Rect(400, 400, 200, 200)}};
  const StackRegistration reg = registerStack(files, rois, params, Progress::none());
  writeRegistration((d / "reg-valid").string(), reg, params);
  Json t = readJsonFile((d / "reg-valid/transforms.json").string());
  t["slices"][1]["whole_tissue"][0][2] = 12345.678;
  const std::string text = t.dump(2);
  writeBytes((d / "transforms-valid.json").string(), text);
  writeBytes((d / "transforms-inf.json").string(), replaceFirst(text, "12345.678", "1e999"));
  writeBytes((d / "transforms-nan.json").string(), replaceFirst(text, "12345.678", "NaN"));
  writeBytes((d / "transforms-null.json").string(), replaceFirst(text, "12345.678", "null"));
  writeBytes((d / "transforms-truncated.json").string(), text.substr(0, text.size() / 2));
  Json extra = t;
  extra["slices"][1]["rois"].push_back(extra["slices"][1]["rois"][0]);
  writeBytes((d / "transforms-roicount.json").string(), extra.dump(2));
  Json ref = t;
  ref["reference"] = 7;
  writeBytes((d / "transforms-reference.json").string(), ref.dump(2));

  Project pr;
  for (const auto& f : files) pr.slices.push_back({f, false});
  pr.rois = {{"v1", rois[0].box0, "#00ff00"}};
  pr.params = params;
  pr.setResult(reg);
  saveProject((d / "project-valid.wsiproj").string(), pr);
  const std::string pj = readBytes((d / "project-valid.wsiproj").string());
  writeBytes((d / "project-truncated.wsiproj").string(), pj.substr(0, pj.size() / 2));
  writeBytes((d / "project-empty.wsiproj").string(), "");
  writeBytes((d / "project-binary.wsiproj").string(), readBytes((tiny / "section-01.tif").string()).substr(0, 3000));
  writeBytes(
      (d / "project-version.wsiproj").string(),
      replaceFirst(pj, "\"format_version\": " + std::to_string(Project::kFormatVersion), "\"format_version\": 99"));
  writeBytes((d / "project-inf.wsiproj").string(), replaceFirst(pj, "\"reference\": 0", "\"reference\": 1e999"));
  writeBytes((d / "project-colour.wsiproj").string(), replaceFirst(pj, "#00ff00", "green"));
  const size_t topRois = pj.find("\n  \"rois\": [");  // the project's own ROIs, not the result's
  writeBytes((d / "project-box.wsiproj").string(),
             pj.substr(0, topRois) + replaceFirst(pj.substr(topRois), "400,", "400.5,"));
  writeBytes((d / "project-utf8.wsiproj").string(), replaceFirst(pj, "\"v1\"", "\"v\xff\xfe\""));
  Json deep = readJsonFile((d / "project-valid.wsiproj").string());
  std::string nested(20000, '[');
  nested += std::string(20000, ']');
  writeBytes((d / "project-deep.wsiproj").string(),
             replaceFirst(pj, "\n  \"rois\": [", "\n  \"rois\": [" + nested + ","));
  Json excl = deep;
  excl["slices"][0]["excluded"] = true;
  writeBytes((d / "project-refexcluded.wsiproj").string(), excl.dump(2));
  Json missing = deep;
  missing["slices"][1]["file"] = (tiny / "no-such-section.tif").string();
  writeBytes((d / "project-missingslide.wsiproj").string(), missing.dump(2));
}

void makeOddPaths(const fs::path& tiny, const fs::path& d) {
  const std::vector<std::string> two = {"section-01.tif", "section-02.tif"};
  copyStack(tiny, d / "with space" / "stack dir", two);
  copyStack(tiny, d / "caf\xe9-\xff\xfe" / "stack", two);  // Latin-1 é and bytes invalid in UTF-8
}

// Lumen mask folders for the two-section registration json/reg-valid (pattern "{stem}_mask.png",
// full-slide frame: a 256² mask = the 1024² slide at 1/4). masks/<case>/ holds section-01's good
// mask and a bad section-02 mask.
void makeMasks(const fs::path& d) {
  cv::Mat good(256, 256, CV_8UC1, cv::Scalar(0));
  cv::circle(good, {125, 125}, 20, cv::Scalar(255), cv::FILLED);
  auto folder = [&](const std::string& name) {
    fs::create_directories(d / name);
    cv::imwrite((d / name / "section-01_mask.png").string(), good);
    return d / name / "section-02_mask.png";
  };
  cv::imwrite(folder("good").string(), good);
  cv::imwrite(folder("aspect").string(), cv::Mat(200, 300, CV_8UC1, cv::Scalar(255)));
  cv::imwrite(folder("larger").string(), cv::Mat(2048, 2048, CV_8UC1, cv::Scalar(255)));
  cv::imwrite(folder("allzero").string(), cv::Mat(256, 256, CV_8UC1, cv::Scalar(0)));
  cv::imwrite(folder("tiny1px").string(), cv::Mat(1, 1, CV_8UC1, cv::Scalar(255)));
  writeBytes(folder("emptyfile").string(), "");
  const std::string png = readBytes((d / "good/section-01_mask.png").string());
  writeBytes(folder("truncated").string(), png.substr(0, png.size() / 2));
  writeBytes(folder("hugeclaim").string(), pngClaiming(1'000'000, 1'000'000));
  fs::create_directories(folder("folder"));
  folder("missing");
  cv::Mat rgb(256, 256, CV_16UC3, cv::Scalar(0, 0, 0));
  cv::circle(rgb, {125, 125}, 20, cv::Scalar(65535, 0, 65535), cv::FILLED);
  cv::imwrite(folder("rgb16").string(), rgb);
}

void makeEval(const fs::path& tiny, const fs::path& d) {
  fs::copy(tiny, d, fs::copy_options::recursive);
  cv::imwrite((d / "masks/section-02_v1.png").string(), cv::Mat(3, 3, CV_8UC1, cv::Scalar(255)));
  writeBytes((d / "masks/section-03_v1.png").string(), "");
}

}  // namespace

std::string makeBadCorpus(const std::string& rootDir) {
  const fs::path root = fs::absolute(rootDir);  // the JSON files hold absolute slide paths
  fs::create_directories(root.parent_path());
  // Parallel test processes: one builds the corpus in place (paths inside it stay valid), the
  // others wait on the lock and find it complete.
  const std::string lockPath = root.string() + ".lock";
  const int lock = ::open(lockPath.c_str(), O_CREAT | O_RDWR, 0644);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) throw std::runtime_error("corpus: cannot lock " + lockPath);
  struct Unlock {
    int fd;
    ~Unlock() { ::close(fd); }
  } unlock{lock};
  // The marker holds the corpus version: a build folder's older corpus is made again, not reused
  // with cases missing. Raise it whenever a case is added or changed.
  const std::string version = "3: implausible results and mask folders (issue 16)";
  if (fs::exists(root / ".complete") && readBytes((root / ".complete").string()) == version) return rootDir;
  fs::remove_all(root);
  fs::create_directories(root);
  generateStack(synthPreset("tiny"), (root / "tiny").string(), Progress::none());
  makeSlides(root / "tiny", root / "slides");
  makeStacks(root / "tiny", root / "slides", root / "stacks");
  fs::create_directories(root / "json");
  makeParams(root / "json");
  makeRegistrationJson(root / "tiny", root / "json");
  makeImplausibleTransforms(root / "json");
  makeOddPaths(root / "tiny", root / "paths");
  makeEval(root / "tiny", root / "eval");
  makeMasks(root / "masks");
  makeMaskFolders(root / "maskfolders");
  writeBytes((root / ".complete").string(), version);
  return rootDir;
}

}  // namespace wsi::robust
