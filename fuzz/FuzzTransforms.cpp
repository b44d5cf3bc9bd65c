// libFuzzer target: the transforms reader (readTransformsJson, as the evaluator, exports and the
// lumen commands read a registration folder), and the merged field built from what it accepted
// (export, map and the registered view build it from any transforms.json that reads).
#include "core/field/MergedField.h"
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
    // The merged field of every slice on a coarse grid (a stored size may be up to 2^18 px), and a
    // point there and back.
    const cv::Size ref = size_t(t.reference) < t.sizes0.size() && t.sizes0[size_t(t.reference)].area() > 0
                             ? t.sizes0[size_t(t.reference)]
                             : cv::Size(4096, 4096);
    wsi::FieldParams p;
    p.gridStepPx = 4096;
    for (size_t i = 0; i < t.files.size() && i < 8; ++i) {
      const wsi::SectionField f = wsi::mergedField(t, int(i), ref, p);
      (void)f.toReference(f.toSection({ref.width / 2.0, ref.height / 2.0}));
    }
  });
  return 0;
}
