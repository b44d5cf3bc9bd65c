#pragma once
// Pipeline step 5 (optional): fine affine registration inside the ROI by Mattes mutual information,
// optimised by stochastic gradient descent over randomly sampled pixels — the Moles Lopez et al.
// method the paper used, which runs elastix (AdvancedMattesMutualInformation, RandomCoordinate
// sampler, StandardGradientDescent / ASGD with a maximum step length). No library available here
// (OpenCV, Eigen) provides MI registration, and ITK/elastix is not a dependency, so it is written
// here with OpenCV for the images and Eigen for the parameters.
//
// Method: T(x) = c + (I + M/r)(x - c) + t maps fixed ROI px to moving ROI px (c = ROI centre, r = RMS
// radius, so all six parameters move points by ~1 px per unit). Mattes MI with a box Parzen window
// for the fixed and a cubic B-spline window for the moving intensities; analytic gradient through
// the moving image gradient at bilinearly sampled random coordinates, new samples every iteration;
// gain a/(A + k + 1)^alpha with a calibrated so that the first step moves the ROI by maxStepLength,
// every step's displacement also bounded by maxStepLength times the same decay. A fixed guard sample
// keeps identity (status Fallback) unless MI improved.
// Measured (512^2 synthetic ROI, inverted intensities): 8000 x 2000 converges to < 0.05 px; with
// maxStepLength 1 the capture range is about 9 deg / 15 px (travel per iteration is bounded), with
// 10 it reaches 12 deg / 20 px. The guard cannot detect a run stopped short or a false MI optimum.
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/common/Status.h"
#include "core/common/Transform.h"

namespace wsi {

struct FineParams {
  bool enabled = false;  // the stage is optional; registerFineMI returns Skipped when false
  // Defaults since issue 17 item 4 (docs/benchmark.md, "A cheaper fine stage"): 500 × 4000 on the ROI
  // rendered at ≤ 768 px aligns the tissue as closely as 2000 × 8000 at level 0, at 1.1–1.5 × the
  // time of a registration without it instead of 8–11 ×. The paper's elastix setting was 2000 × 8000.
  int samples = 4000;          // N_s: random coordinates drawn anew every iteration
  int iterations = 500;        // N_i: per pyramid level (elastix semantics)
  double maxStepLength = 1.0;  // px of the full-resolution ROI: the largest displacement of any ROI
                               // point in one iteration (the paper tried 1, 5, 10, 20)
  int histogramBins = 32;      // joint histogram bins (Parzen windows: box for fixed, cubic B-spline for moving)
  int pyramidLevels = 1;       // 1 = full resolution only; each coarser level halves the ROI and
                               // runs `iterations` more (the input is already close: 1 is enough)
  double stepA = 20.0;         // gain a/(A + k + 1)^alpha: A (elastix SP_A)
  double stepAlpha = 1.0;      // alpha (elastix SP_alpha)
  int guardSamples = 50000;    // fixed sample on which MI before/after are compared
  unsigned seed = 1;           // the run is deterministic for a seed
  // The ROI is rendered so that its longer side is at most this many px (0: level 0, whatever its
  // size). Used by core/register/FineStage; a smaller ROI image makes every iteration cheaper.
  int maxSidePx = 768;
  // The stain gate (core/register/FineStage): keep the result only when the regional stage's
  // stain-invariant cost of the ROI (RoiCost: regional.cost on regional.channel over tissue), which
  // does not see the stains' own structures the way the luminance MI above does, does not get worse
  // by more than stainGateTolerance × its value at identity…
  bool stainGate = true;
  double stainGateTolerance = 0.01;
  // …and, for the mi and ngf costs, only when the two stain images share enough structure to judge
  // by: the similarity (−cost) at identity is at least this (generated stacks 0.33–0.92 nats of MI,
  // real same-stain pairs 0.47–1.55, H&E against an IHC stain 0.02–0.12).
  double stainGateMinSimilarity = 0.05;
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(FineParams, enabled, samples, iterations, maxStepLength, histogramBins,
                                                pyramidLevels, stepA, stepAlpha, guardSamples, seed, maxSidePx,
                                                stainGate, stainGateTolerance, stainGateMinSimilarity)

struct FineInput {
  // Luminance, CV_8U or CV_32F, same size: the ROI of the fixed slice and the ROI of the moving slice
  // already warped by the incoming (regional) estimate, both in the same ROI-local pixel frame.
  cv::Mat fixedGrey, movingGrey;
  cv::Mat fixedMask;  // optional CV_8U, same size: sample only where non-zero (tissue)
};

struct FineResult {
  // 3x3 affine in ROI-local px: maps a point of the warped-moving ROI to the fixed ROI. Identity
  // unless the optimum beats identity by MI on the guard sample.
  Transform movingToFixed = Transform::Identity();
  Transform optimum = Transform::Identity();  // the optimiser's own estimate, even when the guard rejected it
  double miBefore = 0, miAfter = 0;           // MI (nats) at identity and at the result, on the guard sample
  int iterations = 0;                         // iterations run, summed over levels
  double downsample = 1;                      // level-0 px per ROI-local px of movingToFixed (FineStage)
  // The stain gate (FineStage): the regional stage's cost at identity and at the optimum; NaN when
  // it did not run (disabled, or no optimum to judge).
  double stainCostBefore = std::numeric_limits<double>::quiet_NaN();
  double stainCostAfter = std::numeric_limits<double>::quiet_NaN();
  StageStatus status = StageStatus::Skipped;
  bool noGain = false;  // Fallback because the optimum did not beat identity by MI on the guard sample
  std::string message;
  double seconds = 0;
};

// Throws UsageError on misuse (empty or mismatched images, bad types, invalid params); algorithmic
// failure (flat image, empty mask, samples leaving the moving ROI, no gain) is a Fallback result.
FineResult registerFineMI(const FineInput& input, const FineParams& params, Progress& progress);

}  // namespace wsi
