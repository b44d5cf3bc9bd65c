// The paper's own real pair (../shared/data/paknezhad/slice1.png, slice2.png), ROI 580,700,180,200
// around a longitudinal vessel whose lumen holds beige plasma inside a white rim; the ROI centre
// lies on the plasma. Registered with core's registerStack, then segmented as `wsistack-cli lumen`
// does: both sections are segmented, plasma included, nothing is flagged, consecutive Dice >= 0.85.
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "core/lumen/LumenDice.h"
#include "core/lumen/LumenSegmenter.h"
#include "core/register/StackRegistrar.h"

namespace wsi {
namespace {

TEST(LumenPaknezhad, BothSectionsSegmentedPlasmaIncludedDiceAbove085) {
  const std::string dir = std::string(WSI_SHARED_DATA_DIR) + "/paknezhad/";
  if (!std::filesystem::exists(dir + "slice2.png")) GTEST_SKIP() << "shared test data absent: " << dir;
  const RoiSpec roi{"vessel", cv::Rect(580, 700, 180, 200)};
  const StackRegistration reg =
      registerStack({dir + "slice1.png", dir + "slice2.png"}, {roi}, RegistrationParams{}, Progress::none());
  const RoiFrame frame = roiFrame(reg, 0, 0);
  const LumenStack lumen = segmentLumen(frame, LumenParams{}, Progress::none());
  const RegisteredMasks& masks = lumen.masks;
  const std::vector<LumenSectionReport>& reports = lumen.reports;
  ASSERT_EQ(masks.sections.size(), 2u);
  const double d = consecutiveDice(masks).pairDice[0];
  for (size_t k = 0; k < 2; ++k) std::cout << "[ measured ] section " << k + 1 << ": " << reports[k].text() << "\n";
  std::cout << "[ measured ] Paknezhad consecutive lumen Dice " << d << "\n";
  EXPECT_GE(d, 0.85);
  const cv::Point centre(masks.maskSize().width / 2, masks.maskSize().height / 2);  // on the plasma
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(reports[k].status, LumenStatus::Ok) << reports[k].text();
    EXPECT_EQ(masks.sections[k].at<uchar>(centre), 255) << "section " << k + 1;
    // The lumen (rim + plasma) is about 4500 px of the 36000 px ROI; a leak is several times that.
    const int area = cv::countNonZero(masks.sections[k]);
    EXPECT_GT(area, 3000) << "section " << k + 1;
    EXPECT_LT(area, 7000) << "section " << k + 1;
  }
}

}  // namespace
}  // namespace wsi
