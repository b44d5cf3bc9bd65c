#pragma once
// Candidate vessel lumens on a low-magnification image of a slide, with the measurements the
// suggestion score is made of. A lumen is pale (optical density near the glass, far below the
// tissue's), enclosed by tissue (it does not reach the image's edge), and shaped like a cut tube:
//   pale = smoothed mean OD < glass + paleFraction · (tissue − glass); glass = its 2nd percentile,
//   tissue = the median OD of what is clearly not glass;
//   each 8-connected pale region not touching the edge, of plausible size, is a candidate; its
//   lumen is the convex hull of the region (a pale crescent beside plasma or blood is one lumen).
// Measured per candidate: the hull's aspect (minor/major axis, an oblique cut of a tube ≥ ~0.3, a
// tear ≪ 0.1), how deep the region's paleness goes (glass-like, not merely paler tissue), the wall
// (a ring just outside, denser than the tissue further out: CD31, SMA, a dense H&E wall), content
// (a compact non-pale core inside the hull: plasma, red cells) and the outline's smoothness (a
// torn gap is ragged).
#include <vector>

#include <opencv2/core.hpp>

namespace wsi {

struct LumenCandidate {
  cv::Point2d centre;  // analysis px (the hull's centroid)
  double radius = 0;   // analysis px, sqrt(hull area / π)
  double area = 0;     // pale px
  double aspect = 0, depth = 0, wallContrast = 0, content = 0, jaggedness = 0;
};

struct CandidateOptions {
  double minRadius = 2, maxRadius = 1e9;  // analysis px (equivalent radius of the pale region)
  double paleFraction = 0.4;
};

// `rgb` CV_8UC3 (RGB). Also returns the glass and tissue OD levels used.
std::vector<LumenCandidate> findLumenCandidates(const cv::Mat& rgb, const CandidateOptions& options,
                                                double* glassOut = nullptr, double* tissueOut = nullptr);

}  // namespace wsi
