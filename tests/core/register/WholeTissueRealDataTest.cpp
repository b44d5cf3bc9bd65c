// Whole-tissue registration of the BIRL real pairs (../shared/data/birl, 5 % scale), reported as
// landmark TRE before and after. Run by hand:
//   wsistack_core_tests --gtest_also_run_disabled_tests --gtest_filter='*WholeTissueRealData*'
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/SlideFactory.h"
#include "core/register/WholeTissue.h"

namespace wsi {
namespace {

std::vector<cv::Point2d> readLandmarks(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // ",X,Y"
  std::vector<cv::Point2d> pts;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string idx, x, y;
    if (std::getline(ss, idx, ',') && std::getline(ss, x, ',') && std::getline(ss, y, ','))
      pts.emplace_back(std::stod(x), std::stod(y));
  }
  return pts;
}

double meanTre(const std::vector<cv::Point2d>& fixed, const std::vector<cv::Point2d>& moving, const Transform& t) {
  double sum = 0;
  const size_t n = std::min(fixed.size(), moving.size());
  for (size_t i = 0; i < n; ++i) sum += cv::norm(apply(t, moving[i]) - fixed[i]);
  return n ? sum / n : 0;
}

TEST(WholeTissueRealData, DISABLED_BirlPairs) {
  const std::string dir = std::string(WSI_SHARED_DATA_DIR) + "/birl/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no " << dir;
  for (const char* stem : {"rat-kidney_/scale-5pc/Rat-Kidney_", "lesions_/scale-5pc/Izd2-29-041-w35_"}) {
    const std::string fixedName = std::string(stem) + "HE";
    const std::string movingName =
        std::string(stem) + (std::string(stem).find("Rat") != std::string::npos ? "PanCytokeratin" : "proSPC");
    for (const char* method : {"mumford-shah", "kmeans"}) {
      WholeTissueParams params;
      params.segment.method = enumFromName<SegmentMethod>(method, "method");
      const PreparedSlice f = prepareSlice(*openSlide(dir + fixedName + ".jpg"), params, Progress::none());
      const PreparedSlice m = prepareSlice(*openSlide(dir + movingName + ".jpg"), params, Progress::none());
      const WholeTissueResult r = alignWholeTissue(f, m, params, Progress::none());
      const auto lf = readLandmarks(dir + fixedName + ".csv"), lm = readLandmarks(dir + movingName + ".csv");
      const double diag = std::hypot(f.level0Size.width, f.level0Size.height);
      const double before = meanTre(lf, lm, Transform::Identity()), after = meanTre(lf, lm, r.movingToFixed);
      std::printf(
          "  %-40s %-12s %dx%d: angle %+.1f deg, conf %.2f, TRE %.1f -> %.1f px (rTRE %.4f -> %.4f), "
          "prepare %.0f+%.0f ms, align %.0f ms\n",
          movingName.c_str(), method, f.level0Size.width, f.level0Size.height, r.angleDeg, r.confidence, before, after,
          before / diag, after / diag, f.seconds * 1e3, m.seconds * 1e3, r.seconds * 1e3);
      EXPECT_EQ(r.status, StageStatus::Ok);
      // The kidney's PanCytokeratin stain leaves the cortex almost as light as the background, so
      // thresholding and segmentation see a different shape than in the H&E: known to fail (with
      // confidence ~0); only the lesion pair is expected to improve.
      if (movingName.find("proSPC") != std::string::npos) {
        EXPECT_LT(after, 0.2 * before);
      }
    }
  }
}

}  // namespace
}  // namespace wsi
