#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/synth/SynthParams.h"

namespace wsi {

TEST(SynthParams, PresetsAreValidAndDiffer) {
  for (const auto& name : synthPresetNames()) EXPECT_TRUE(synthPreset(name).validate().empty()) << name;
  EXPECT_EQ(synthPreset("demo").sections, 8);
  EXPECT_EQ(synthPreset("demo").width, 4096);
  EXPECT_EQ(synthPreset("large").width, 40000);
  EXPECT_THROW(synthPreset("nope"), UsageError);
}

TEST(SynthParams, JsonRoundTripKeepsDefaultsForMissingKeys) {
  SynthParams p = synthPreset("tiny");
  p.seed = 77;
  const Json j = p;
  const SynthParams q = paramsFromJson<SynthParams>(j, "test");
  EXPECT_EQ(q.seed, 77u);
  EXPECT_EQ(q.width, 1024);
  const SynthParams r = paramsFromJson<SynthParams>(Json{{"sections", 3}}, "test");
  EXPECT_EQ(r.sections, 3);
  EXPECT_EQ(r.width, SynthParams{}.width);
  try {
    paramsFromJson<SynthParams>(Json{{"sections", 0}, {"jpegQuality", 300}}, "bad.json");
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("sections"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("jpegQuality"), std::string::npos);
  }
}

TEST(SynthParams, StainsAndLumenContentRoundTripThroughJson) {
  SynthParams p = synthPreset("multistain");
  EXPECT_EQ(p.stains, (std::vector<std::string>{"cd31-sma", "he", "cd31", "nuclear"}));
  EXPECT_EQ(p.sections, 8);
  EXPECT_EQ(p.width, 6000);
  p.stains = {"ki67", "he"};
  p.lumenContent = 0.25, p.lumenContentFill = 0.5, p.redCellDensity = 0.6, p.stainHueDeg = 3, p.wallRaggedness = 0.1;
  const SynthParams q = paramsFromJson<SynthParams>(Json(p), "test");
  EXPECT_EQ(q.stains, p.stains);
  EXPECT_EQ(q.lumenContent, 0.25);
  EXPECT_EQ(q.lumenContentFill, 0.5);
  EXPECT_EQ(q.redCellDensity, 0.6);
  EXPECT_EQ(q.stainHueDeg, 3);
  EXPECT_EQ(q.wallRaggedness, 0.1);
  // An old synth_params.json (no such keys) keeps today's single combined stain and empty lumens.
  const SynthParams old = paramsFromJson<SynthParams>(Json{{"sections", 3}}, "old.json");
  EXPECT_EQ(old.stains, std::vector<std::string>{"combined"});
  EXPECT_EQ(old.lumenContent, 0.0);
  EXPECT_EQ(old.stainHueDeg, 0.0);
}

TEST(SynthParams, ValidateNamesAnUnknownStainProtocol) {
  SynthParams p;
  p.stains = {"he", "cd13", "cd31"};
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("'cd13'"), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("cd31-sma"), std::string::npos) << "the message lists the known names: " << problems[0];
  p.stains.clear();
  p.lumenContent = 1.5;
  p.wallRaggedness = -1;
  const auto more = p.validate();
  EXPECT_EQ(more.size(), 3u);
}

}  // namespace wsi
