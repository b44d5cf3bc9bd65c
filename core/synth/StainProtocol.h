#pragma once
// Stain protocols of the synthetic sections: which tissue structure carries which chromogen, as
// optical-density (OD) concentrations per stain. A section is rendered as
// OD(channel) = background + Σ_stain vector(stain, channel) · concentration(stain), then 10^-OD.
// "combined" is the generator's original all-in-one stain (H&E-like tissue, CD31-DAB wall, SMA red
// ring) and renders exactly as before the protocols existed; the others follow real stains:
// H&E, and IHC sections with a hematoxylin counterstain in which different structures are positive.
#include <random>
#include <string>
#include <vector>

namespace wsi::synth {

// Concentrations: hematoxylin, eosin, DAB, fast red, neutral grey, haemoglobin (unstained red cells).
struct Conc {
  float h = 0, e = 0, d = 0, r = 0, n = 0, b = 0;
};

// Coefficients of one protocol. Every "× …" is a factor on a tissue signal computed by the renderer
// (SectionRenderer.cpp: shade); the rest are concentrations per unit of a structure.
struct StainProtocol {
  const char* name = "combined";
  bool ihc = false;            // hematoxylin counterstain + chromogen, no eosin
  float tissueHem = 1;         // × the tissue's diffuse hematoxylin (more in epithelium)
  float nucleusHem = 1;        // × the nuclei's hematoxylin (the counterstain's strength)
  float cytoEosin = 1;         // × eosin of cytoplasm and stroma
  float fibreEosin = 0.12f;    // eosin per unit of collagen fibre
  float neutral = 1;           // × the tissue's neutral grey
  float fibreNeutral = 0.02f;  // neutral grey per unit of fibre
  float cellDab = 0.55f;       // DAB of the positive cells (6 % of the cells: CD31+ capillary endothelium)
  float cellHem = 0.15f;       // their hematoxylin
  float ki67Fraction = 0;      // fraction of the other nuclei that are DAB-positive (Ki67)
  float ki67Dab = 0;
  float wallDab = 0.5f;   // vessel wall (endothelium + intima): DAB × (0.6 + 0.7 fine)
  float wallDabFade = 0;  // DAB falls by this fraction from the lumen's edge to the wall's outside
  float wallHem = 0.05f;
  float wallEosin = 0;   // × (0.6 + 0.6 medium)
  float smaRed = 0.45f;  // smooth-muscle ring: fast red × (0.6 + 0.6 medium)
  float smaEosin = 0;
  float backgroundDab = 0;                                   // non-specific DAB over the tissue
  float lumenHem = 1, lumenEosin = 1, lumenNeutral = 0.01f;  // the empty lumen's faint haze
  Conc plasma{0.01f, 0.10f, 0, 0, 0.02f, 0};                 // lumen content (LumenContent.h)
  Conc redCell{0, 0.45f, 0, 0, 0.01f, 0.12f};
  Conc leukocyte{0.55f, 0.05f, 0, 0, 0.02f, 0};
  // Unit OD vectors (R, G, B) of hematoxylin and eosin; the default is Ruifrok & Johnston's.
  float hematoxylinOd[3] = {0.650f, 0.704f, 0.286f};
  float eosinOd[3] = {0.072f, 0.990f, 0.105f};
};

// nullptr for an unknown name.
const StainProtocol* findStainProtocol(const std::string& name);
std::vector<std::string> stainProtocolNames();  // "combined", "he", "cd31-sma", "cd31", "nuclear", "ki67"

// Unit OD vectors (R, G, B) of the stains in Conc order (h, e, d, r, b; n is grey).
struct StainVectors {
  float v[5][3];
};
// The protocol's hematoxylin and eosin, Ruifrok & Johnston's DAB and fast red, and haemoglobin of
// unstained red cells (absorbs blue most: the Soret band, then green: the Q bands).
StainVectors baseStainVectors(const StainProtocol& protocol = StainProtocol{});
// Each vector turned by an angle uniform in ±maxDeg about a random axis perpendicular to it: a
// slide's own hue of each stain. maxDeg = 0 returns `base` unchanged and draws nothing.
StainVectors perturbStainVectors(const StainVectors& base, double maxDeg, std::mt19937_64& rng);

}  // namespace wsi::synth
