#pragma once
// Parameters of the synthetic serial-section stack generator (core/synth). Plain struct, JSON
// round trip (missing keys keep their defaults), validate() lists every problem.
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/Json.h"

namespace wsi {

struct SynthParams {
  std::string preset = "demo";  // name recorded in the ground truth only
  uint64_t seed = 1;
  int sections = 8;
  int width = 4096;  // level-0 px of every section
  int height = 4096;
  int vessels = 3;            // main vessel tubes; one extra branch tube is added when >= 1
  bool branch = true;         // add a branch tube leaving vessel 1…
  double branchStart = -0.4;  // …at this fraction of the sectioned depth (< 0: before the first section)
  double mpp = 0.5;           // microns per level-0 pixel
  double sectionThicknessUm = 4.0;
  int tileSize = 256;
  int jpegQuality = 90;
  double tissueFraction = 0.62;   // tissue diameter / section side
  double lumenRadiusMin = 0.015;  // lumen radius as a fraction of the section side
  double lumenRadiusMax = 0.04;
  double maxTiltDeg = 40.0;  // largest angle between a vessel axis and the section normal
  int artefactsMin = 1;      // tissue artefacts per section (tear, fold, compression, missing)
  int artefactsMax = 3;
  int debrisPerSection = 12;             // debris and stain blobs outside the tissue
  double maxTranslationFraction = 0.15;  // of the side
  bool rotate = true;                    // rotation uniform over the full circle…
  double maxRotationDeg = 180.0;         // …or, when below 180, uniform in ±this (a small-rotation stack)
  double warpAmplitude = 3.0;            // px at level 0 per 4096 px of side
  double stainVariation = 0.15;          // relative spread of the per-section stain concentrations
  // Stain protocol of each section, cycled over the stack (StainProtocol.h): "combined" (the
  // all-in-one stain of the first generator), "he", "cd31-sma", "cd31", "nuclear", "ki67".
  std::vector<std::string> stains = {"combined"};
  double stainHueDeg = 0;          // per section, each stain's OD vector turned by up to this angle
  double lumenContent = 0;         // fraction of the vessels whose lumens hold plasma, red cells, leukocytes
  double lumenContentFill = 0.75;  // radius of the content / the lumen's (1: all but a thin rim)
  double redCellDensity = 0.5;     // red cells per lattice cell of 7.5 µm inside the content
  double wallRaggedness = 0;       // roughness of the lumen's edge, a fraction of the radius
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SynthParams, preset, seed, sections, width, height, vessels, branch,
                                                branchStart, mpp, sectionThicknessUm, tileSize, jpegQuality,
                                                tissueFraction, lumenRadiusMin, lumenRadiusMax, maxTiltDeg,
                                                artefactsMin, artefactsMax, debrisPerSection, maxTranslationFraction,
                                                rotate, maxRotationDeg, warpAmplitude, stainVariation, stains,
                                                stainHueDeg, lumenContent, lumenContentFill, redCellDensity,
                                                wallRaggedness)

// "demo" (8 x 4096², 3 vessels, seed 1), "bench" (12 x 8192²), "large" (1 x 40000²), "tiny" (4 x 1024²),
// "multistain" (8 x 6000², stained in turn cd31-sma, he, cd31, nuclear; half the lumens with content),
// "small-vessels" (8 x 6000², 4 vessels of lumen radius 8–40 px tilted up to 30°: boxes of 96–440 px).
// Throws UsageError for an unknown name.
SynthParams synthPreset(const std::string& name);
std::vector<std::string> synthPresetNames();

}  // namespace wsi
