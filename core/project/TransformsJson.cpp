#include "core/project/TransformsJson.h"

#include "core/common/Error.h"

namespace wsi {

LoadedTransforms transformsFromJson(const Json& j, const std::string& subject) {
  LoadedTransforms t;
  try {
    if (!j.is_object()) throw IoError(subject, "transforms: must be an object");
    t.reference = j.at("reference").get<int>();
    for (const auto& r : j.at("rois")) t.rois.push_back({r.at("name"), rectFromJson(r.at("box"), subject)});
    t.regionalToRef.resize(t.rois.size());
    t.finalToRef.resize(t.rois.size());
    for (const auto& s : j.at("slices")) {
      t.files.push_back(s.at("file"));
      t.wholeToRef.push_back(transformFromJson(s.at("whole_tissue"), subject));
      const auto& rois = s.at("rois");
      if (rois.size() != t.rois.size()) throw IoError(subject, "transforms: a slice lists a different number of ROIs");
      for (size_t r = 0; r < rois.size(); ++r) {
        t.regionalToRef[r].push_back(transformFromJson(rois[r].at("regional"), subject));
        t.finalToRef[r].push_back(transformFromJson(rois[r].at("matrix"), subject));
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw IoError(subject, std::string("transforms: malformed: ") + e.what());
  } catch (const UsageError& e) {
    throw IoError(subject, "transforms: " + e.reason());
  }
  if (t.reference < 0 || t.reference >= int(t.files.size()))
    throw IoError(subject, "transforms.reference: out of range");
  return t;
}

}  // namespace wsi
