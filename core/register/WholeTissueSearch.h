#pragma once
// The engine of the whole-tissue search: SSD of a fixed image against a rotated moving image for
// every translation at once, by FFT cross-correlation with zero padding (no wrap-around):
//     SSD(t) = sum A^2 + sum B_theta^2 - 2 (A * B_theta)(t)
// Images are CV_32F with 0 as background, so the plain SSD counts tissue against background as a
// mismatch and sliding the tissue off the other one is penalised. The reported cost is the SSD
// normalised by sum A^2 + sum B_theta^2: 0 for a perfect match, 1 for no overlap at all.
#include <opencv2/core.hpp>

#include "core/common/Transform.h"

namespace wsi {

// Pixel-centre-exact scaling by `s` as cv::resize(fx = fy = s) does: q = s (p + 0.5) - 0.5.
inline Transform translate(double tx, double ty) { return rigid(0, tx, ty); }

class RotationCorrelator {
 public:
  struct Score {
    double angleRad = 0;
    double cost = 1;    // normalised SSD at the best translation
    cv::Point2d shift;  // canvas -> fixed translation at the optimum (sub-pixel)
  };

  RotationCorrelator(const cv::Mat& fixed, const cv::Mat& moving);
  // Best translation and its cost with the moving image rotated by `angleRad` about its centre.
  Score evaluate(double angleRad) const;
  // Moving px -> fixed px for a score returned by evaluate().
  Transform transform(const Score& s) const;

 private:
  cv::Mat m_moving;
  cv::Mat m_fixedSpectrum;  // CCS-packed DFT of the zero-padded fixed image
  cv::Size m_dftSize;
  cv::Size m_fixedSize;
  int m_canvas = 0;  // side of the square canvas holding the rotated moving image
  double m_sumFixed2 = 0;
};

}  // namespace wsi
