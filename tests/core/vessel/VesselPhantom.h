#pragma once
// Lumen masks of tube models (the generator's VesselTube, core/synth/TissueBlock.h) rendered
// through a straight stack without motion: the lumen of a section is where the generator's
// renderer puts it (SectionRenderer.cpp: the tilt-corrected distance to the tube's centre below its
// radius), without its noise. The truth comes from the same tube model.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/lumen/RegisteredMasks.h"
#include "core/synth/TissueBlock.h"
#include "core/vessel/CentrelineScore.h"

namespace wsi::test {

struct PhantomStack {
  cv::Rect box0{0, 0, 400, 400};
  double downsample = 1, mpp = 0.5, thicknessUm = 4;
  int sections = 30;
  double zOf(int k) const { return k * thicknessUm; }
};

inline cv::Point2d phantomPixelCentre(const PhantomStack& s, int col, int row) {
  return {s.box0.x + s.downsample * col + 0.5 * (s.downsample - 1),
          s.box0.y + s.downsample * row + 0.5 * (s.downsample - 1)};
}

inline RegisteredMasks phantomMasks(const std::vector<synth::VesselTube>& tubes, const PhantomStack& s) {
  RegisteredMasks m;
  m.roiName = "phantom";
  m.box0 = s.box0;
  m.downsample = s.downsample;
  m.mppX = m.mppY = s.mpp;
  const cv::Size size = m.maskSize();
  for (int k = 0; k < s.sections; ++k) {
    cv::Mat mask(size, CV_8U, cv::Scalar(0));
    const double z = s.zOf(k);
    for (const auto& t : tubes) {
      if (!t.existsAt(z)) continue;
      const Eigen::Vector2d c = t.centre(z), g = t.slope(z);
      const double gn = g.norm(), cosTilt = 1.0 / std::sqrt(1.0 + gn * gn), r = t.radius(z);
      const Eigen::Vector2d d = gn > 1e-9 ? Eigen::Vector2d(g / gn) : Eigen::Vector2d(1, 0);
      for (int row = 0; row < size.height; ++row)
        for (int col = 0; col < size.width; ++col) {
          const cv::Point2d p = phantomPixelCentre(s, col, row);
          const double dx = p.x - c.x(), dy = p.y - c.y();
          const double al = (dx * d.x() + dy * d.y()) * cosTilt, pe = dy * d.x() - dx * d.y();
          if (al * al + pe * pe < r * r) mask.at<uint8_t>(row, col) = 255;
        }
    }
    m.sections.push_back(mask);
  }
  return m;
}

// The tubes' centre lines over the stack's depth (from a branch's start), µm, every 0.25 µm of z.
inline TruthVesselModel phantomTruth(const std::vector<synth::VesselTube>& tubes, const PhantomStack& s) {
  TruthVesselModel t;
  const double zEnd = s.zOf(s.sections - 1);
  for (const auto& tube : tubes) {
    TruthTube tt;
    tt.id = tube.id;
    const double z0 = tube.parent >= 0 ? std::max(0.0, tube.z0) : 0.0;
    for (double z = z0; z <= zEnd + 1e-9; z += 0.25) {
      const Eigen::Vector2d c = tube.centre(z);
      tt.points.push_back({Eigen::Vector3d(c.x() * s.mpp, c.y() * s.mpp, z), tube.radius(z) * s.mpp});
    }
    if (tube.parent >= 0 && tube.z0 >= 0 && tube.z0 <= zEnd)
      t.branchPoints.emplace_back(tube.centre(tube.z0).x() * s.mpp, tube.centre(tube.z0).y() * s.mpp, tube.z0);
    t.tubes.push_back(tt);
  }
  return t;
}

// A straight or gently curved tube through the middle of the phantom box.
inline synth::VesselTube phantomTube(const PhantomStack& s, double radiusPx, double slopeX, double curveAmpPx = 0,
                                     double periodUm = 300) {
  synth::VesselTube t;
  t.id = "t1";
  t.mpp = s.mpp;
  t.p0 = {s.box0.x + s.box0.width * 0.5 - slopeX * s.zOf(s.sections - 1) / s.mpp * 0.5, s.box0.y + s.box0.height * 0.5};
  t.g = {slopeX, 0};
  t.w = 2 * 3.14159265358979 / periodUm;
  t.a = {0, curveAmpPx};
  t.r0 = radiusPx;
  return t;
}

// A parent tube (radius 36 px, straight through the stack) with a side branch (radius 22 px) leaving
// it at z = 40 µm: 40 sections in a 500 × 400 px box.
inline std::vector<synth::VesselTube> branchingTubes(PhantomStack& s) {
  s.sections = 40;
  s.box0 = {0, 0, 500, 400};
  synth::VesselTube parent = phantomTube(s, 36, 0.0);
  parent.p0.x() = 170;
  synth::VesselTube branch = parent;
  branch.id = "t2";
  branch.parent = 0;
  branch.z0 = 40;
  branch.p0 = parent.centre(branch.z0);
  branch.r0 = 22;
  branch.g = {1.2, 0.2};
  return {parent, branch};
}

// The same parent with a side branch (radius 22 px) that leaves it at z = 40 µm at a shallow
// angle: its lumen stays joined to the parent's up to the last section (the top face shows one
// lumen with a bulge), as on the small-vessels stacks with `branchStart` 0.3.
inline std::vector<synth::VesselTube> mergedBranchTubes(PhantomStack& s) {
  std::vector<synth::VesselTube> t = branchingTubes(s);
  t[1].g = {0.22, 0.0};
  return t;
}

}  // namespace wsi::test
