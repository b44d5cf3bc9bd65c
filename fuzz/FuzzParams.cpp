// libFuzzer target: the registration parameters reader (paramsFromJson<RegistrationParams>), on any
// input that parses as JSON, and readJsonFile on the raw bytes.
#include "core/common/Json.h"
#include "core/register/StackRegistrar.h"
#include "fuzz/FuzzUtil.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = wsi::fuzz::scratchPath("params.json");
  wsi::fuzz::writeFile(path, data, size);
  wsi::fuzz::expectOnlyWsiErrors("readJsonFile+paramsFromJson", [&] {
    const wsi::Json j = wsi::readJsonFile(path);
    const auto p = wsi::paramsFromJson<wsi::RegistrationParams>(j, path);
    (void)wsi::Json(p).dump();
  });
  return 0;
}
