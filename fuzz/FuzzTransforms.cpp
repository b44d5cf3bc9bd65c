// libFuzzer target: the transforms reader (readTransformsJson, as the evaluator, exports and the
// lumen commands read a registration folder).
#include "core/register/RegistrationIo.h"
#include "fuzz/FuzzUtil.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = wsi::fuzz::scratchPath("transforms.json");
  wsi::fuzz::writeFile(path, data, size);
  wsi::fuzz::expectOnlyWsiErrors("readTransformsJson", [&] {
    const wsi::StackTransforms t = wsi::readTransformsJson(path);
    // What users of the result do first: index the per-ROI, per-slice matrices.
    for (size_t r = 0; r < t.rois.size(); ++r)
      for (size_t i = 0; i < t.files.size(); ++i) (void)t.finalToRef.at(r).at(i)(0, 0);
    (void)t.wholeToRef.at(size_t(t.reference));
  });
  return 0;
}
