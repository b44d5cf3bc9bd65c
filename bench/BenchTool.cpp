// wsi-bench-tool: small image helpers for the benchmark (bench/run.sh, bench/realdata.sh).
//   export-level SLIDE MAXSIDE OUT.mhd        whole slide, power-of-two downsample so the longer side
//                                             is <= MAXSIDE; prints the downsample used
//   export-roi SLIDE X Y W H OUT.mhd          level-0 crop (parts outside the slide are white)
//   overlay FIXED MOVING M9 X Y W H OUT.png [DS]   checkerboard of FIXED and MOVING warped by M9 (9
//                                             comma-separated numbers, row-major, moving px -> fixed px),
//                                             box X,Y,W,H in fixed level-0 px, read at downsample DS (1)
//   lumen-dice FIXED MOVING M9 X Y W H        Dice of the bright (lumen) component at the box centre,
//                                             FIXED vs MOVING warped into FIXED's frame; prints it
//   tile-residual FIXED MOVING M9 X Y W H DS TILE   landmark-free alignment error per tile (RealDataTools.h)
//   export-png SLIDE DSX DSY OUT.png          the whole slide at downsamples DSX, DSY (prints the size)
//   similarity FIXED MOVING MAXSIDE           SIFT + RANSAC similarity moving -> fixed (RealDataTools.h)
// The .mhd images are inverted luminance (tissue bright, glass dark: elastix's centre-of-gravity
// initialisation then finds the tissue) with Origin/Spacing set so that elastix's physical
// coordinates ARE level-0 pixel coordinates of the slide (pixel j of a level with downsample d is
// centred on level-0 coordinate (j + 0.5) d - 0.5). Elastix transforms are then level-0 maps.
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

// MOVING's pixels seen in FIXED's level-0 box: dst(p) = moving(M^-1 (p + box.tl)).
cv::Mat warpIntoBox(const wsi::SlidePtr& moving, const cv::Mat& m, const cv::Rect& box) {
  cv::Mat shift = cv::Mat::eye(3, 3, CV_64F);
  shift.at<double>(0, 2) = box.x, shift.at<double>(1, 2) = box.y;
  const cv::Mat boxToMoving = m.inv() * shift;  // box px -> moving px
  // Read the moving region the box maps onto, with a margin.
  std::vector<cv::Point2f> corners = {{0, 0}, {float(box.width), 0}, {0, float(box.height)},
                                      {float(box.width), float(box.height)}};
  std::vector<cv::Point2f> mapped;
  cv::perspectiveTransform(corners, mapped, boxToMoving);
  const cv::Rect src = cv::boundingRect(mapped) + cv::Size(4, 4) - cv::Point(2, 2);
  const cv::Mat patch = moving->readRegionAt(1.0, src);
  cv::Mat toPatch = cv::Mat::eye(3, 3, CV_64F);
  toPatch.at<double>(0, 2) = -src.x, toPatch.at<double>(1, 2) = -src.y;
  const cv::Mat a = (toPatch * boxToMoving)(cv::Rect(0, 0, 3, 2));
  cv::Mat out;
  cv::warpAffine(patch, out, a, box.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar(255, 255, 255));
  return out;
}

// The bright component containing the box centre (Otsu on the grey box, then a small opening).
cv::Mat lumenAtCentre(const cv::Mat& rgb) {
  cv::Mat grey, bin, labels;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::GaussianBlur(grey, grey, cv::Size(0, 0), 2.0);
  cv::threshold(grey, bin, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  cv::morphologyEx(bin, bin, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
  cv::connectedComponents(bin, labels, 8, CV_32S);
  const int id = labels.at<int>(rgb.rows / 2, rgb.cols / 2);
  if (id == 0) return cv::Mat::zeros(rgb.size(), CV_8U);
  return labels == id;
}

int lumenDice(const std::string& fixed, const std::string& moving, const cv::Mat& m, const cv::Rect& box) {
  const cv::Mat a = lumenAtCentre(wsi::openSlide(fixed)->readRegionAt(1.0, box));
  const cv::Mat b = lumenAtCentre(warpIntoBox(wsi::openSlide(moving), m, box));
  const double inter = cv::countNonZero(a & b), sum = cv::countNonZero(a) + cv::countNonZero(b);
  std::printf("%.4f %d %d\n", sum > 0 ? 2 * inter / sum : 0.0, cv::countNonZero(a), cv::countNonZero(b));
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
    std::cerr << "usage: wsi-bench-tool export-level SLIDE MAXSIDE OUT.mhd | export-roi SLIDE X Y W H OUT.mhd |\n"
                 "       overlay FIXED MOVING M9 X Y W H OUT.png [DS] | lumen-dice FIXED MOVING M9 X Y W H |\n"
                 "       tile-residual FIXED MOVING M9 X Y W H DS TILE | export-png SLIDE DSX DSY OUT.png |\n"
                 "       similarity FIXED MOVING MAXSIDE\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wsi-bench-tool: " << e.what() << '\n';
    return 1;
  }
}
