#include "core/synth/SynthParams.h"

#include "core/common/Error.h"
#include "core/synth/StainProtocol.h"

namespace wsi {

std::vector<std::string> SynthParams::validate() const {
  std::vector<std::string> p;
  auto need = [&p](bool ok, const std::string& what) {
    if (!ok) p.push_back(what);
  };
  need(sections >= 1 && sections <= 999, "sections: must be in 1..999, got " + std::to_string(sections));
  need(width >= 256 && width <= 200000, "width: must be in 256..200000, got " + std::to_string(width));
  need(height >= 256 && height <= 200000, "height: must be in 256..200000, got " + std::to_string(height));
  need(vessels >= 0 && vessels <= 16, "vessels: must be in 0..16, got " + std::to_string(vessels));
  need(mpp > 0.01 && mpp < 100, "mpp: must be in (0.01, 100), got " + std::to_string(mpp));
  need(sectionThicknessUm > 0 && sectionThicknessUm < 1000, "sectionThicknessUm: must be > 0");
  need(tileSize >= 64 && tileSize <= 4096 && tileSize % 16 == 0,
       "tileSize: must be a multiple of 16 in 64..4096, got " + std::to_string(tileSize));
  need(jpegQuality >= 1 && jpegQuality <= 100, "jpegQuality: must be in 1..100, got " + std::to_string(jpegQuality));
  need(tissueFraction >= 0.2 && tissueFraction <= 0.7, "tissueFraction: must be in 0.2..0.7");
  need(lumenRadiusMin >= 0.001 && lumenRadiusMin <= lumenRadiusMax && lumenRadiusMax <= 0.08,
       "lumenRadiusMin/Max: need 0.001 <= min <= max <= 0.08");
  need(maxTiltDeg >= 0 && maxTiltDeg <= 60, "maxTiltDeg: must be in 0..60");
  need(branchStart >= -1 && branchStart <= 0.8, "branchStart: must be in -1..0.8");
  need(artefactsMin >= 0 && artefactsMin <= artefactsMax && artefactsMax <= 8,
       "artefactsMin/Max: need 0 <= min <= max <= 8");
  need(debrisPerSection >= 0 && debrisPerSection <= 200, "debrisPerSection: must be in 0..200");
  need(maxTranslationFraction >= 0 && maxTranslationFraction <= 0.3, "maxTranslationFraction: must be in 0..0.3");
  need(maxRotationDeg >= 0 && maxRotationDeg <= 180, "maxRotationDeg: must be in 0..180");
  need(warpAmplitude >= 0 && warpAmplitude <= 50, "warpAmplitude: must be in 0..50");
  need(stainVariation >= 0 && stainVariation <= 0.5, "stainVariation: must be in 0..0.5");
  need(!stains.empty() && stains.size() <= 999, "stains: must list 1..999 stain protocols");
  std::string known;
  for (const auto& n : synth::stainProtocolNames()) known += (known.empty() ? "" : ", ") + n;
  for (const auto& s : stains)
    need(synth::findStainProtocol(s) != nullptr, "stains: unknown stain protocol '" + s + "' (known: " + known + ")");
  need(stainHueDeg >= 0 && stainHueDeg <= 20, "stainHueDeg: must be in 0..20");
  need(lumenContent >= 0 && lumenContent <= 1, "lumenContent: must be in 0..1");
  need(lumenContentFill >= 0.1 && lumenContentFill <= 1, "lumenContentFill: must be in 0.1..1");
  need(redCellDensity >= 0 && redCellDensity <= 1, "redCellDensity: must be in 0..1");
  need(wallRaggedness >= 0 && wallRaggedness <= 0.2, "wallRaggedness: must be in 0..0.2");
  return p;
}

SynthParams synthPreset(const std::string& name) {
  SynthParams p;
  p.preset = name;
  if (name == "demo") return p;
  if (name == "bench") {
    p.sections = 12;
    p.width = p.height = 8192;
    return p;
  }
  if (name == "large") {
    p.sections = 1;
    p.width = p.height = 40000;
    return p;
  }
  if (name == "tiny") {
    p.sections = 4;
    p.width = p.height = 1024;
    p.debrisPerSection = 6;
    p.lumenRadiusMin = 0.03;
    p.lumenRadiusMax = 0.045;
    return p;
  }
  if (name == "multistain") {  // the same tissue stained in turn, as real serial stacks are
    p.sections = 8;
    p.width = p.height = 6000;
    p.stains = {"cd31-sma", "he", "cd31", "nuclear"};
    p.stainHueDeg = 4;
    p.lumenContent = 0.5;
    p.wallRaggedness = 0.06;
    return p;
  }
  if (name == "small-vessels") {  // issue 17: radii 8–40 px, tilted up to 30°, boxes from 96 px
    p.sections = 8;
    p.width = p.height = 6000;
    p.vessels = 4;
    p.lumenRadiusMin = 8.0 / 6000;
    p.lumenRadiusMax = 40.0 / 6000;
    p.maxTiltDeg = 30;
    return p;
  }
  throw UsageError("--preset",
                   "unknown preset '" + name + "' (known: demo, bench, large, tiny, multistain, small-vessels)");
}

std::vector<std::string> synthPresetNames() {
  return {"demo", "bench", "large", "tiny", "multistain", "small-vessels"};
}

}  // namespace wsi
