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

}  // namespace wsi
