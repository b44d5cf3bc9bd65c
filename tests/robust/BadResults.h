#pragma once
// The part of the bad-input corpus (BadCorpus.h) that holds damaged results (issue 16): matrices no
// registration produces in transforms.json and a project, and mask folders with absurd numbers.
#include <filesystem>

namespace wsi::robust {

// Next to json/reg-valid and json/project-valid.wsiproj (made first) in `jsonDir`:
//   transforms-<case>.json            singular, 1e300 entry, tiny scale, huge shift, not affine
//   reg-<case>/                       reg-valid with that transforms.json (for the CLI)
//   project-singular.wsiproj          the valid project with a singular ROI matrix
void makeImplausibleTransforms(const std::filesystem::path& jsonDir);

// `dir`/<case>/: a mask folder as `wsistack-cli lumen` writes it (ROI v1 of json/reg-valid, two
// sections) — "valid" — and copies whose masks.json holds a zero, negative or 1e300 number.
void makeMaskFolders(const std::filesystem::path& dir);

}  // namespace wsi::robust
