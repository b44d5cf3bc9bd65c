#pragma once
// wsi-bench-tool commands for the real-data benchmark (bench/realdata.py):
//   tile-residual FIXED MOVING M9 X Y W H DS TILE   the landmark-free alignment error, raw per tile
//   export-png SLIDE DSX DSY OUT.png                the whole slide at downsamples DSX, DSY (>= 1, fractional)
//   similarity FIXED MOVING MAXSIDE                 SIFT + RANSAC similarity, moving -> fixed (scale calibration)
//   overlay FIXED MOVING M9 X Y W H OUT.png [DS]    checkerboard (checkerboard() below)
#include <string>

#include <opencv2/core.hpp>

namespace bench {

// MOVING warped by `m` (moving level-0 px -> fixed level-0 px) into FIXED's level-0 box, both read at
// downsample `ds`, split into `tile`-px tiles (at ds). Per tile, on stdout as JSON: its centre in fixed
// level-0 px; the shift (px at ds; the content of the fixed tile at p is found at p + (dx, dy) in the
// warped moving tile) by phase correlation, refined to sub-pixel by ECC, with the phase-correlation peak
// response and the ECC correlation; the grey standard deviation of both tiles; whether the moving slide
// covers the whole tile ("covered" 1 or 0). Both images go through core's renderWarped. The gates and
// the median are bench/realdata_residual.py's.
int tileResidual(const std::string& fixed, const std::string& moving, const cv::Mat& m, const cv::Rect& box, double ds,
                 int tile);

// Checkerboard of FIXED and MOVING warped by `m` over FIXED's level-0 box, both at downsample `ds`
// (8 cells along the shorter side, at least 16 px); written as PNG.
int checkerboard(const std::string& fixed, const std::string& moving, const cv::Mat& m, const cv::Rect& box, double ds,
                 const std::string& out);

// Pixel j of the output is centred on level-0 dsx j + (dsx - 1)/2 (and the same in y).
int exportPng(const std::string& slide, double dsx, double dsy, const std::string& out);

// The similarity moving level-0 px -> fixed level-0 px fitted (RANSAC) to SIFT matches between the two
// slides' thumbnails (longer side <= maxSide); prints JSON {scale, angle_deg, matrix, matches, inliers,
// affine} (affine: the full affine fitted to the same matches, to see whether the pixels are square).
// The scanners carry no µm per pixel: this calibrates their relative pixel size (bench/realdata.py).
int fitSimilarity(const std::string& fixed, const std::string& moving, int maxSide);

// A slide turned by `angleDeg` (counter-clockwise on screen) about its centre, the corners filled
// with the median colour of its top and bottom rows (the glass), then the central `keep` fraction
// of each side kept (keep < 1: tissue that fills the frame). Writes OUT.png and prints the 9
// numbers (row-major) of the map input level-0 px -> output px, for the landmarks
// (bench/realdata_rotations.py).
int rotateCrop(const std::string& slide, double angleDeg, double keep, const std::string& out);

}  // namespace bench
