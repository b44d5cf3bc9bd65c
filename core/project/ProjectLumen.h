#pragma once
// The lumen masks of a project's result, embedded in the project file (one file stays one atomic
// write, and a project moved or autosaved keeps its masks):
//
//   "lumen": [ { "roi": "v1", "box": [x, y, w, h], "downsample": 2, "mpp": [0.5, 0.5],
//                "origin": "segmented" | "imported" | "drawn", "edited": false,
//                "sections": ["<base64 PNG>" | null, ...],   // one per slice of the result
//                "notes": ["...", ...],                      // optional, per section
//                "dice": [d01 | null, ...] } ]               // written for readers; recomputed on load
//
// Each PNG is the section's mask in the registered ROI frame (8-bit, 0 outside, 255 lumen) of
// RegisteredMasks::maskSize(); null = no mask for that section.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/lumen/RegisteredMasks.h"

namespace wsi {

struct ProjectLumen {
  RegisteredMasks masks;
  std::string origin = "segmented";  // "segmented" | "imported" | "drawn"
  bool edited = false;
  std::vector<std::string> notes;  // per section (may be empty)
};

Json lumenToJson(const std::vector<ProjectLumen>& lumen);
// `sections`: the result's slice count. Throws IoError(subject, "lumen[i].<field>: …").
std::vector<ProjectLumen> lumenFromJson(const Json& j, size_t sections, const std::string& subject);

// RFC 4648 base64 (no line breaks). Written here: neither the JSON library nor OpenCV offers it.
std::string toBase64(const std::vector<unsigned char>& bytes);
// False on a character outside the alphabet or a bad length.
bool fromBase64(const std::string& text, std::vector<unsigned char>& bytes);

}  // namespace wsi
