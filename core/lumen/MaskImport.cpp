#include "core/lumen/MaskImport.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/io/NaturalSort.h"
#include "core/register/WarpedRegion.h"

namespace wsi {
namespace fs = std::filesystem;

std::vector<std::string> MaskImportParams::validate() const {
  std::vector<std::string> p;
  if (pattern != "order" && pattern.find("{stem}") == std::string::npos && pattern.find("{index") == std::string::npos)
    p.push_back("pattern: must be \"order\" or contain {stem} or {index}, got \"" + pattern + "\"");
  check::range(p, "maxAspectMismatch", maxAspectMismatch, 0.0, 1.0);
  return p;
}

int MaskImportReport::matched() const {
  return int(std::count_if(sections.begin(), sections.end(), [](const MaskMatch& m) { return !m.maskFile.empty(); }));
}

std::string MaskImportReport::text() const {
  std::ostringstream s;
  s << matched() << " of " << sections.size() << " section(s) have a mask\n";
  for (const auto& m : sections)
    s << "  section " << m.section + 1 << " (" << fs::path(m.slide).filename().string()
      << "): " << (m.maskFile.empty() ? m.note : fs::path(m.maskFile).filename().string() + " — " + m.note) << "\n";
  for (const auto& f : unusedFiles) s << "  unused: " << fs::path(f).filename().string() << "\n";
  return s.str();
}

namespace {

void replaceAll(std::string& s, const std::string& key, const std::string& value) {
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
    s.replace(at, key.size(), value);
}

std::string padded(int v, int width) {
  std::string s = std::to_string(v);
  return std::string(size_t(std::max(0, width - int(s.size()))), '0') + s;
}

std::string expand(std::string pattern, const std::string& slide, int k, const std::string& roi) {
  replaceAll(pattern, "{stem}", fs::path(slide).stem().string());
  replaceAll(pattern, "{index0}", std::to_string(k));
  replaceAll(pattern, "{index2}", padded(k + 1, 2));
  replaceAll(pattern, "{index3}", padded(k + 1, 3));
  replaceAll(pattern, "{index}", std::to_string(k + 1));
  replaceAll(pattern, "{roi}", roi);
  return pattern;
}

std::vector<std::string> imageFiles(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (e.is_regular_file() && (ext == ".png" || ext == ".tif" || ext == ".tiff")) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end(), naturalLess);
  return out;
}

}  // namespace

MaskImportReport matchMaskFiles(const std::vector<std::string>& slides, const std::string& maskDir,
                                const MaskImportParams& params, const std::string& roiName) {
  check::throwIfInvalid(params.validate(), "mask import parameters");
  std::error_code ec;
  if (!fs::is_directory(maskDir, ec)) throw IoError(maskDir, "mask folder does not exist");
  const std::vector<std::string> files = imageFiles(maskDir);
  std::set<std::string> used;
  MaskImportReport r;
  for (size_t k = 0; k < slides.size(); ++k) {
    MaskMatch m{int(k), slides[k], {}, {}};
    if (params.pattern == "order") {
      if (k < files.size()) m.maskFile = files[k];
      else m.note = "no file (only " + std::to_string(files.size()) + " mask file(s) in the folder)";
    } else {
      const std::string name = expand(params.pattern, slides[k], int(k), roiName);
      const fs::path p = fs::path(maskDir) / name;
      if (fs::is_regular_file(p, ec)) m.maskFile = p.string();
      else m.note = "no file " + name;
    }
    if (!m.maskFile.empty()) m.note = "matched", used.insert(m.maskFile);
    r.sections.push_back(m);
  }
  for (const auto& f : files)
    if (!used.count(f)) r.unusedFiles.push_back(f);
  return r;
}

namespace {

// Non-zero in any colour channel (alpha ignored) -> 255; any depth.
cv::Mat readBinaryMask(const std::string& file) {
  cv::Mat m = cv::imread(file, cv::IMREAD_UNCHANGED);
  if (m.empty()) throw IoError(file, "cannot read mask image (not a PNG/TIFF image, or corrupt)");
  std::vector<cv::Mat> ch;
  cv::split(m, ch);
  cv::Mat any = ch[0] > 0;
  for (size_t c = 1; c < std::min<size_t>(3, ch.size()); ++c) any |= ch[c] > 0;
  return any;
}

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

void checkAspect(const cv::Size& mask, const cv::Size& target, double tol, const std::string& file,
                 const std::string& what) {
  const double sx = double(target.width) / mask.width, sy = double(target.height) / mask.height;
  if (std::abs(sx - sy) > tol * std::max(sx, sy))
    throw IoError(file, "mask is " + sizeText(mask) + ", its aspect ratio does not match the " + what + " (" +
                            sizeText(target) + ")");
}

}  // namespace

cv::Mat maskToFrame(const RoiFrame& frame, int k, const cv::Mat& mask, const MaskImportParams& params,
                    const std::string& file) {
  const cv::Size out = frameSize(frame);
  if (params.frame == MaskFrame::Roi) {
    checkAspect(mask.size(), frame.roi.box0.size(), params.maxAspectMismatch, file, "ROI box");
    cv::Mat r;
    const bool shrink = mask.cols > out.width;
    cv::resize(mask, r, out, 0, 0, shrink ? cv::INTER_AREA : cv::INTER_NEAREST);
    return r >= 128;
  }
  const cv::Size slide = frame.sizes0.at(size_t(k));
  if (slide.area() == 0) throw IoError(frame.files.at(size_t(k)), "slide size unknown (unreadable slide)");
  checkAspect(mask.size(), slide, params.maxAspectMismatch, file, "slide");
  const double sx = double(slide.width) / mask.cols, sy = double(slide.height) / mask.rows;
  if (sx < 1 - params.maxAspectMismatch)
    throw IoError(file, "mask is " + sizeText(mask.size()) + ", larger than the slide (" + sizeText(slide) + ")");
  // Mask pixel j is centred on level-0 sx·j + (sx − 1)/2 (the pyramid's pixel-centre convention).
  Transform m = Transform::Identity();
  m(0, 0) = sx, m(1, 1) = sy, m(0, 2) = 0.5 * (sx - 1), m(1, 2) = 0.5 * (sy - 1);
  return renderWarpedMask(mask, {0, 0}, frame.toRef.at(size_t(k)) * m, frame.downsample, frameRect(frame));
}

RegisteredMasks importMasks(const RoiFrame& frame, MaskImportReport& report, const MaskImportParams& params) {
  check::throwIfInvalid(params.validate(), "mask import parameters");
  if (report.sections.size() != frame.files.size())
    throw UsageError("mask import", "the report lists " + std::to_string(report.sections.size()) +
                                        " sections, the stack has " + std::to_string(frame.files.size()));
  RegisteredMasks out = emptyMasks(frame);
  for (auto& m : report.sections) {
    if (m.maskFile.empty()) continue;
    const cv::Mat mask = readBinaryMask(m.maskFile);
    cv::Mat placed = maskToFrame(frame, m.section, mask, params, m.maskFile);
    if (cv::countNonZero(mask) == 0) m.note = "empty mask", m.warning = true;
    else if (cv::countNonZero(placed) == 0) m.note = "no lumen inside the ROI", m.warning = true;
    out.sections[size_t(m.section)] = placed;
  }
  return out;
}

}  // namespace wsi
