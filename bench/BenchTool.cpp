// wsi-bench-tool: small image helpers for the benchmark (bench/run.sh, bench/realdata.sh).
//   export-level SLIDE MAXSIDE OUT.mhd        whole slide, power-of-two downsample so the longer side
//                                             is <= MAXSIDE; prints the downsample used
//   export-roi SLIDE X Y W H OUT.mhd          level-0 crop (parts outside the slide are white)
//   overlay FIXED MOVING M9 X Y W H OUT.png [DS]   checkerboard of FIXED and MOVING warped by M9 (9
//                                             comma-separated numbers, row-major, moving px -> fixed px),
//                                             box X,Y,W,H in fixed level-0 px, read at downsample DS (1)
//   lumen-dice FIXED MOVING M9 X Y W H        Dice of the product's lumen masks (core/lumen, seeded at
//                                             the box centre) of FIXED and MOVING warped into FIXED's frame
//   lumen-truth STACK REG LUMEN               Dice of the lumen masks in LUMEN (lumen --out of the
//                                             registration REG) against the generated STACK's truth lumens
//   tile-residual FIXED MOVING M9 X Y W H DS TILE   landmark-free alignment error per tile (RealDataTools.h)
//   export-png SLIDE DSX DSY OUT.png          the whole slide at downsamples DSX, DSY (prints the size)
//   similarity FIXED MOVING MAXSIDE           SIFT + RANSAC similarity moving -> fixed (RealDataTools.h)
//   rotate-crop SLIDE ANGLE KEEP OUT.png      the slide turned and cropped; prints the map (RealDataTools.h)
// The .mhd images are inverted luminance (tissue bright, glass dark: elastix's centre-of-gravity
// initialisation then finds the tissue) with Origin/Spacing set so that elastix's physical
// coordinates ARE level-0 pixel coordinates of the slide (pixel j of a level with downsample d is
// centred on level-0 coordinate (j + 0.5) d - 0.5). Elastix transforms are then level-0 maps.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/RealDataTools.h"
#include "core/io/SlideFactory.h"
#include "core/lumen/LumenDice.h"
#include "core/lumen/LumenSegmenter.h"
#include "core/lumen/MaskFolder.h"
#include "core/lumen/RoiFrame.h"
#include "core/lumen/TruthLumen.h"
#include "core/metrics/Evaluation.h"
#include "core/metrics/GroundTruth.h"

namespace {

cv::Mat invertedLuminance(const cv::Mat& rgb) {
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return 255 - grey;
}

void writeMhd(const std::string& path, const cv::Mat& img, double spacing, double ox, double oy) {
  const std::string raw = path.substr(0, path.size() - 4) + ".raw";
  std::ofstream h(path);
  h << "ObjectType = Image\nNDims = 2\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
    << "CompressedData = False\nTransformMatrix = 1 0 0 1\nOffset = " << ox << ' ' << oy
    << "\nCenterOfRotation = 0 0\nElementSpacing = " << spacing << ' ' << spacing << "\nDimSize = " << img.cols << ' '
    << img.rows << "\nElementType = MET_UCHAR\nElementDataFile = "
    << raw.substr(raw.find_last_of('/') == std::string::npos ? 0 : raw.find_last_of('/') + 1) << '\n';
  std::ofstream r(raw, std::ios::binary);
  for (int y = 0; y < img.rows; ++y) r.write(reinterpret_cast<const char*>(img.ptr(y)), img.cols);
  if (!h || !r) throw std::runtime_error("cannot write " + path);
}

int exportLevel(const std::string& slidePath, int maxSide, const std::string& out) {
  const wsi::SlidePtr s = wsi::openSlide(slidePath);
  const cv::Size size = s->levelSize(0);
  int ds = 1;
  while (std::max(size.width, size.height) / ds > maxSide) ds *= 2;
  const cv::Mat img = s->readRegionAt(ds, cv::Rect(0, 0, size.width, size.height));
  writeMhd(out, invertedLuminance(img), ds, 0.5 * ds - 0.5, 0.5 * ds - 0.5);
  std::cout << ds << '\n';
  return 0;
}

int exportRoi(const std::string& slidePath, const cv::Rect& box, const std::string& out) {
  const wsi::SlidePtr s = wsi::openSlide(slidePath);
  writeMhd(out, invertedLuminance(s->readRegionAt(1.0, box)), 1.0, box.x, box.y);
  return 0;
}

cv::Mat parseMatrix(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) v.push_back(std::stod(item));
  if (v.size() != 9) throw std::runtime_error("a matrix needs 9 comma-separated numbers");
  return cv::Mat(3, 3, CV_64F, v.data()).clone();
}

// The product's lumen segmentation (core/lumen, as `wsistack-cli lumen` runs it) of the two-section
// stack FIXED, MOVING (M9: moving -> fixed level-0 px) in the box, seeded at its centre; the Dice
// is the one the product reports. Prints "dice area_fixed area_moving" (mask px), the sections'
// reports on stderr.
int lumenDice(const std::string& fixed, const std::string& moving, const cv::Mat& m, const cv::Rect& box) {
  wsi::StackTransforms t;
  t.files = {fixed, moving};
  t.rois = {{"roi", box}};
  wsi::Transform toRef;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) toRef(r, c) = m.at<double>(r, c);
  t.finalToRef = {{wsi::identity(), toRef}};
  const wsi::RoiFrame frame = wsi::roiFrame(t, 0, 0);
  const wsi::LumenStack lumen = wsi::segmentLumen(frame, wsi::LumenParams{}, wsi::Progress::none());
  const wsi::RegisteredMasks& masks = lumen.masks;
  const std::vector<wsi::LumenSectionReport>& reports = lumen.reports;
  for (size_t k = 0; k < reports.size(); ++k) std::cerr << "section " << k + 1 << ": " << reports[k].text() << '\n';
  const double d = wsi::consecutiveDice(masks).pairDice.at(0);
  std::printf("%.4f %d %d\n", std::isfinite(d) ? d : 0.0, cv::countNonZero(masks.sections[0]),
              cv::countNonZero(masks.sections[1]));
  return 0;
}

// Dice of every section's mask in LUMEN (a `wsistack-cli lumen --out` folder of the registration
// REG of the generated STACK) against the truth lumen warped with the same transforms: one line per
// section, then the medians.
int lumenTruth(const std::string& stack, const std::string& regDir, const std::string& lumenDir) {
  const wsi::GroundTruth truth = wsi::readGroundTruth(stack);
  const wsi::StackTransforms t = wsi::readTransformsJson(regDir + "/transforms.json");
  std::vector<double> own, merged;
  for (size_t r = 0; r < t.rois.size(); ++r) {
    const wsi::RegisteredMasks masks = wsi::readMaskFolder(lumenDir + "/" + t.rois[r].name);
    const wsi::RoiFrame frame = wsi::roiFrame(t, int(r), masks.downsample);
    const std::string id = wsi::matchVessel(truth, t.rois[r].name, t.rois[r].box0, t.reference);
    for (size_t k = 0; k < masks.sections.size(); ++k) {
      const cv::Mat o = wsi::truthLumen(truth, frame, k, id, false), m = wsi::truthLumen(truth, frame, k, id, true);
      if (o.empty() || masks.sections[k].empty()) continue;
      own.push_back(wsi::dice(masks.sections[k], o));
      merged.push_back(wsi::dice(masks.sections[k], m));
      std::printf("%s %zu own %.4f merged %.4f\n", t.rois[r].name.c_str(), k + 1, own.back(), merged.back());
    }
  }
  std::printf("median own %.4f merged %.4f n %zu\n", wsi::median(own), wsi::median(merged), own.size());
  return 0;
}

cv::Rect boxArgs(char** a) { return {std::stoi(a[0]), std::stoi(a[1]), std::stoi(a[2]), std::stoi(a[3])}; }

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "export-level" && argc == 5) return exportLevel(argv[2], std::stoi(argv[3]), argv[4]);
    if (cmd == "export-roi" && argc == 8) return exportRoi(argv[2], boxArgs(argv + 3), argv[7]);
    if (cmd == "overlay" && (argc == 10 || argc == 11)) {
      return bench::checkerboard(argv[2], argv[3], parseMatrix(argv[4]), boxArgs(argv + 5),
                                 argc == 11 ? std::stod(argv[10]) : 1.0, argv[9]);
    }
    if (cmd == "lumen-dice" && argc == 9) return lumenDice(argv[2], argv[3], parseMatrix(argv[4]), boxArgs(argv + 5));
    if (cmd == "tile-residual" && argc == 11) {
      return bench::tileResidual(argv[2], argv[3], parseMatrix(argv[4]), boxArgs(argv + 5), std::stod(argv[9]),
                                 std::stoi(argv[10]));
    }
    if (cmd == "export-png" && argc == 6) {
      return bench::exportPng(argv[2], std::stod(argv[3]), std::stod(argv[4]), argv[5]);
    }
    if (cmd == "similarity" && argc == 5) return bench::fitSimilarity(argv[2], argv[3], std::stoi(argv[4]));
    if (cmd == "lumen-truth" && argc == 5) return lumenTruth(argv[2], argv[3], argv[4]);
    if (cmd == "rotate-crop" && argc == 6)
      return bench::rotateCrop(argv[2], std::stod(argv[3]), std::stod(argv[4]), argv[5]);
    std::cerr << "usage: wsi-bench-tool export-level SLIDE MAXSIDE OUT.mhd | export-roi SLIDE X Y W H OUT.mhd |\n"
                 "       overlay FIXED MOVING M9 X Y W H OUT.png [DS] | lumen-dice FIXED MOVING M9 X Y W H |\n"
                 "       lumen-truth STACK REG LUMEN | tile-residual FIXED MOVING M9 X Y W H DS TILE |\n"
                 "       export-png SLIDE DSX DSY OUT.png | similarity FIXED MOVING MAXSIDE |\n"
                 "       rotate-crop SLIDE ANGLE KEEP OUT.png\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wsi-bench-tool: " << e.what() << '\n';
    return 1;
  }
}
