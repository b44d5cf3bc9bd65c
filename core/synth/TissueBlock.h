#pragma once
// The 3D tissue block every section is cut from: an irregular outline and the vessel tubes.
// Block coordinates: x, y in level-0 px (the block centre is the section centre), z in µm.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/synth/SynthParams.h"

namespace wsi::synth {

struct TissueOutline {
  double cx = 0, cy = 0;                 // centre (block px)
  double r0 = 0;                         // base radius (px)
  std::array<double, 6> amp{}, phase{};  // harmonics k = 2..7
  double zDrift = 0;                     // slow change of the harmonics with z (per µm)
  double radius(double theta, double zUm) const;
  double maxRadius() const;  // over theta, z = 0
  double minRadius() const;
};

// One vessel tube. Centre line c(z) = p0 + g·(z - z0)/mpp + a·sin(w (z - z0) + phi); radius r(z).
struct VesselTube {
  std::string id;
  int parent = -1;  // index of the parent tube for a branch
  double z0 = 0;    // µm; a branch exists only for z >= z0
  Eigen::Vector2d p0{0, 0}, g{0, 0}, a{0, 0}, phi{0, 0};
  double w = 0;   // rad per µm
  double r0 = 0;  // lumen radius (px)
  double rAmp = 0, rW = 0, rPhi = 0;
  double wallFrac = 0.25;  // CD31 wall thickness / lumen radius
  double smaFrac = 0;      // SMA ring thickness / lumen radius (0 = none)
  double mpp = 0.5;
  // Lumen content (plasma, red cells): none when contentFill = 0. Its size and the side it settles
  // on drift slowly along the tube (sections 4 µm apart see nearly the same mass).
  double contentFill = 0, contentFillAmp = 0, contentW = 0, contentPhase = 0;
  double contentAngle = 0, contentTurn = 0, contentShift = 0, contentRim = 0.08;

  bool existsAt(double zUm) const { return parent < 0 || zUm >= z0; }
  Eigen::Vector2d centre(double zUm) const;
  Eigen::Vector2d slope(double zUm) const;  // d centre / d z in px per px
  double radius(double zUm) const;
};

class TissueBlock {
 public:
  explicit TissueBlock(const SynthParams& params);
  const SynthParams& params() const { return m_params; }
  const TissueOutline& outline() const { return m_outline; }
  const std::vector<VesselTube>& tubes() const { return m_tubes; }
  double sectionZ(int index) const { return index * m_params.sectionThicknessUm; }
  double side() const;  // min(width, height)

 private:
  void makeTubes();
  void fillLumens();  // draws from its own random stream: the tubes are the same with or without content
  SynthParams m_params;
  TissueOutline m_outline;
  std::vector<VesselTube> m_tubes;
};

}  // namespace wsi::synth
