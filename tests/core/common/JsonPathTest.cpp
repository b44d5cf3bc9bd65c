#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/common/Json.h"

using namespace wsi;

// Linux paths are bytes: a non-UTF-8 one goes into JSON as hex and comes back byte for byte; a
// UTF-8 one stays a plain string (every earlier file still reads).
TEST(JsonPath, RoundTripsUtf8AndOtherBytes) {
  for (const std::string& p : {std::string("/data/stack dir/section-01.tif"), std::string("/data/Schnitt ä 1.svs"),
                               std::string("/data/caf\xe9-\xff\xfe/s.tif"), std::string("")}) {
    const Json j = pathToJson(p);
    const Json reread = Json::parse(dumpJson(j));
    EXPECT_EQ(pathFromJson(reread, "t.json"), p);
  }
  EXPECT_TRUE(pathToJson("/data/Schnitt ä 1.svs").is_string());
  const Json odd = pathToJson("/d/caf\xe9");
  ASSERT_TRUE(odd.is_object());
  EXPECT_EQ(odd.at("bytes"), "2f642f636166e9");
  EXPECT_EQ(odd.at("display"), "/d/caf\xef\xbf\xbd");  // U+FFFD where the byte was
}

TEST(JsonPath, MalformedPathIsAnIoErrorNamingTheFile) {
  for (const char* text : {R"({"bytes": "2f6"})", R"({"bytes": "zz"})", R"({"display": "x"})", "42", "null"}) {
    try {
      pathFromJson(Json::parse(text), "t.json");
      ADD_FAILURE() << text << " was accepted";
    } catch (const IoError& e) {
      EXPECT_EQ(e.subject(), "t.json") << text;
    }
  }
}

// A message quoting a non-UTF-8 path is written with U+FFFD, not an exception.
TEST(JsonPath, DumpReplacesInvalidBytes) {
  const std::string text = dumpJson(Json{{"message", "cannot read /d/caf\xe9"}});
  EXPECT_NE(text.find("cannot read /d/caf\xef\xbf\xbd"), std::string::npos) << text;
}
