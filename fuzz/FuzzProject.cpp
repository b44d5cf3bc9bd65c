// libFuzzer target: the project reader (loadProject from a file holding the input bytes).
#include "core/project/Project.h"
#include "fuzz/FuzzUtil.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = wsi::fuzz::scratchPath("project.wsiproj");
  wsi::fuzz::writeFile(path, data, size);
  wsi::fuzz::expectOnlyWsiErrors("loadProject", [&] {
    const wsi::Project p = wsi::loadProject(path);
    (void)wsi::projectToJson(p).dump();  // what the GUI does next: show and save it again
    (void)p.registrationParams();
  });
  return 0;
}
