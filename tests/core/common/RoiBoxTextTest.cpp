// The "x,y,w,h[,name]" parser shared by `wsistack-cli register --roi` and `wsistack --roi`.
#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/common/RoiBoxText.h"

namespace wsi {
namespace {

std::string reasonOf(const std::string& text) {
  try {
    parseRoiBoxText(text);
  } catch (const UsageError& e) {
    EXPECT_EQ(e.subject(), "--roi " + text);
    return e.reason();
  }
  return "accepted";
}

TEST(RoiBoxText, ParsesBoxAndName) {
  const RoiBoxText a = parseRoiBoxText("10,20,300,400");
  EXPECT_EQ(a.box0, cv::Rect(10, 20, 300, 400));
  EXPECT_TRUE(a.name.empty());
  const RoiBoxText b = parseRoiBoxText(" 0 , 7,1, 2 ,  vessel A ");
  EXPECT_EQ(b.box0, cv::Rect(0, 7, 1, 2));
  EXPECT_EQ(b.name, "vessel A");
  EXPECT_EQ(parseRoiBoxText("1,2,3,4,artery, left branch").name, "artery, left branch");  // commas kept
  EXPECT_TRUE(parseRoiBoxText("1,2,3,4,").name.empty());                                  // empty: the default
}

TEST(RoiBoxText, RefusesWithTheReason) {
  EXPECT_EQ(reasonOf("10,10"), "expected x,y,w,h[,name]");
  EXPECT_EQ(reasonOf(""), "expected x,y,w,h[,name]");
  EXPECT_EQ(reasonOf("1e3,5,10,10"), "'1e3' is not a whole number");
  EXPECT_EQ(reasonOf("1,2,,4"), "'' is not a whole number");
  EXPECT_EQ(reasonOf("1,2,3.5,4"), "'3.5' is not a whole number");
  EXPECT_EQ(reasonOf("1,2,99999999999,4"), "'99999999999' is not a whole number");  // beyond int
  EXPECT_EQ(reasonOf("-1,2,3,4"), "x and y must not be negative (level-0 px of the slide)");
  EXPECT_EQ(reasonOf("1,2,0,4"), "width and height must be positive");
  EXPECT_EQ(reasonOf("1,2,3,-4"), "width and height must be positive");
}

TEST(RoiBoxText, AnUnnamedBoxIsNumberedByItsPositionSkippingNamesInUse) {
  EXPECT_EQ(defaultRoiName(1, {}), "ROI 1");
  EXPECT_EQ(defaultRoiName(3, {"vessel", "ROI 1"}), "ROI 3");
  EXPECT_EQ(defaultRoiName(2, {"ROI 2", "ROI 3"}), "ROI 4");
  EXPECT_EQ(defaultRoiName(0, {}), "ROI 1");
}

}  // namespace
}  // namespace wsi
