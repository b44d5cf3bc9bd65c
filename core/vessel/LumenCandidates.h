#pragma once
// Candidate vessel lumens on a low-magnification image of a slide, with the measurements the
// suggestion score is made of. A lumen is pale (optical density near the glass, far below the
// tissue's), enclosed by tissue (it does not reach the image's edge), and shaped like a cut tube:
//   pale = smoothed mean OD < glass + paleFraction · (tissue − glass); glass = its 2nd percentile,
//   tissue = the median OD of what is clearly not glass;
//   each 8-connected pale region not touching the edge, of plausible size, is a candidate; its
//   lumen is the convex hull of the region (a pale crescent beside plasma or blood is one lumen).
// A lumen full of plasma and red cells is not pale, but a wall denser than the tissue encloses it:
// so also, at `enclosedLevels` OD levels between the tissue's median and its 95th percentile, each
// region below the level that does not touch the edge, channels under 3 px through the wall cut and
// its holes (red cells) filled, is an `enclosed` candidate.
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
  double solidity = 0;    // region area / hull area
  bool enclosed = false;  // found as a region a denser wall encloses, not as a pale one
};

struct CandidateOptions {
  double minRadius = 2, maxRadius = 1e9;  // analysis px (equivalent radius of the pale region)
  double paleFraction = 0.4;
  int enclosedLevels = 3;  // levels between the tissue's median and dense OD at which enclosed regions are sought
};

// `rgb` CV_8UC3 (RGB). Also returns the glass and tissue OD levels used.
std::vector<LumenCandidate> findLumenCandidates(const cv::Mat& rgb, const CandidateOptions& options,
                                                double* glassOut = nullptr, double* tissueOut = nullptr);

}  // namespace wsi
