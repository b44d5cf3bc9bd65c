#pragma once
// Colour deconvolution (Ruifrok & Johnston, Anal. Quant. Cytol. Histol. 2001): light through a
// stained section obeys Beer–Lambert, so in optical density OD_c = −log10((I_c + 1) / 256) every
// stain adds a fixed RGB direction scaled by its amount. With three stain directions (a 3×3 matrix
// S) the amounts are S⁻¹·OD per pixel.
//
// Registration across stains (H&E, then CD31, SMA, Ki67 … each with a hematoxylin counterstain)
// needs an image every section shares: the hematoxylin amount. It is taken from a three-stain
// basis hematoxylin / eosin / DAB, so neither eosin (H&E) nor DAB (most IHC) leaks into it; a red
// chromogen (fast red, AEC) lies between eosin and DAB and leaks little. The hematoxylin direction
// can be estimated per slide (Macenko et al., ISBI 2009: the two extreme OD directions in the plane
// of the two principal components of the stained pixels' OD), and is used only when it is
// plausible — near the reference direction and well separated from the other stain; on poorly
// separated real slides (JPEG, low magnification) the reference is kept.
//
// Images for registration are 8-bit "as a section stained with that alone would look in grey":
// 255·10^(−amount), so glass is white and more stain is darker, like a luminance image.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"

namespace wsi {

enum class StainChannel {
  Luminance,       // Rec. 601 grey of the RGB image (the paper's input)
  Hematoxylin,     // hematoxylin amount from colour deconvolution
  OpticalDensity,  // mean OD of the three channels: every stain, the tissue itself
};
template <>
struct EnumNames<StainChannel> {
  static constexpr std::pair<StainChannel, std::string_view> names[] = {
      {StainChannel::Luminance, "luminance"},
      {StainChannel::Hematoxylin, "hematoxylin"},
      {StainChannel::OpticalDensity, "optical-density"}};
};

struct StainParams {
  StainChannel channel = StainChannel::Hematoxylin;
  bool estimateHematoxylin = true;  // per slide (Macenko), kept only when plausible (below)
  double minOpticalDensity = 0.15;  // pixels below this OD in any channel are not used to estimate
  double percentile = 1.0;          // robust extremes of the OD angle (per cent at each end)
  double maxAngleDeg = 20.0;        // an estimated H further than this from the reference is dropped
  double minSeparationDeg = 20.0;   // … and so is one closer than this to the other stain
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(StainParams, channel, estimateHematoxylin, minOpticalDensity,
                                                percentile, maxAngleDeg, minSeparationDeg)

// Unit OD directions (R, G, B) of the stains; the defaults are Ruifrok & Johnston's reference values.
struct StainVectors {
  cv::Vec3d hematoxylin = reference(0.650, 0.704, 0.286);
  cv::Vec3d eosin = reference(0.072, 0.990, 0.105);
  cv::Vec3d dab = reference(0.268, 0.570, 0.776);
  static cv::Vec3d reference(double r, double g, double b);  // normalised
};

// What was used for one slide: the hematoxylin direction and where it came from.
struct StainBasis {
  StainVectors vectors;
  bool estimated = false;  // true: vectors.hematoxylin is the slide's own (Macenko)
  double angleDeg = 0;     // angle between the estimated H and the reference H (when estimated)
  std::string note;        // why an estimate was not used, empty otherwise
};
Json stainBasisToJson(const StainBasis& b);

// OD of an RGB CV_8UC3 image as CV_32FC3 (table lookup).
cv::Mat opticalDensity(const cv::Mat& rgb);

// The slide's stain basis from an RGB image of it (any resolution; `mask` CV_8U non-zero = use,
// may be empty). Falls back to the reference vectors when estimation is off or implausible.
StainBasis estimateStainBasis(const cv::Mat& rgb, const cv::Mat& mask, const StainParams& params);

// Amount of hematoxylin per pixel (CV_32F, OD units, ≥ 0) by the three-stain deconvolution.
cv::Mat hematoxylinAmount(const cv::Mat& rgb, const StainBasis& basis);
// Mean OD of the three channels (CV_32F, ≥ 0): the tissue channel.
cv::Mat meanOpticalDensity(const cv::Mat& rgb);

// The 8-bit registration image of `rgb` (CV_8UC3 RGB or CV_8UC1 grey) for `channel`: glass white,
// stain dark. A grey input is returned as it is for every channel.
cv::Mat stainImage(const cv::Mat& rgb, StainChannel channel, const StainBasis& basis);
// An amount (OD units) as the 8-bit grey of a section stained with it alone: 255·10^(−amount).
cv::Mat amountToGrey(const cv::Mat& amount);

}  // namespace wsi
