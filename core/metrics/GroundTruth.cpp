#include "core/metrics/GroundTruth.h"

#include <filesystem>
#include <limits>

#include "core/common/Error.h"
#include "core/common/Json.h"

namespace wsi {

const TruthVesselSection* TruthSection::vessel(const std::string& id) const {
  for (const auto& v : vessels)
    if (v.id == id) return &v;
  return nullptr;
}

Transform GroundTruth::trueToRef(int i, int ref) const {
  return sections.at(ref).blockToSection * sections.at(i).blockToSection.inverse();
}

GroundTruth readGroundTruth(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "ground_truth.json").string();
  const Json j = readJsonFile(path);
  GroundTruth gt;
  gt.dir = dir;
  try {
    gt.mpp = j.value("mpp", 0.0);
    for (const auto& v : j.at("vessels")) gt.vessels.push_back({v.at("id"), rectFromJson(v.at("roi"), path)});
    for (const auto& s : j.at("sections")) {
      TruthSection ts;
      ts.file = (std::filesystem::path(dir) / s.at("file").get<std::string>()).string();
      ts.blockToSection = transformFromJson(s.at("block_to_section"), path);
      ts.zUm = s.value("z_um", 0.0);
      for (const auto& v : s.at("vessels")) {
        TruthVesselSection tv;
        tv.id = v.at("id");
        tv.maskPath = (std::filesystem::path(dir) / v.at("mask").get<std::string>()).string();
        tv.maskOffset = {v.at("mask_offset").at(0).get<int>(), v.at("mask_offset").at(1).get<int>()};
        tv.roiCenter = {v.at("roi_center").at(0).get<double>(), v.at("roi_center").at(1).get<double>()};
        tv.contentFraction = v.value("content_fraction", 0.0);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (const auto& p : v.value("roi_landmarks", Json::array()))
          tv.landmarks.push_back(p.is_null() ? cv::Point2d(nan, nan)
                                             : cv::Point2d(p.at(0).get<double>(), p.at(1).get<double>()));
        ts.vessels.push_back(tv);
      }
      gt.sections.push_back(std::move(ts));
    }
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path, std::string("malformed ground truth: ") + e.what());
  }
  return gt;
}

}  // namespace wsi
