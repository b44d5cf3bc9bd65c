#pragma once
// Shared by the libFuzzer targets: a per-process scratch file for readers that only take a path,
// and the rule for exceptions. A reader may reject any input with wsi::Error (IoError/UsageError:
// a message naming the source); any other exception escaping it is a finding (an unclear error)
// and aborts, like a sanitizer report.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "core/common/Error.h"

namespace wsi::fuzz {

inline std::string scratchPath(const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/wsi-fuzz-" + std::to_string(::getpid()) + "-" + name;
}

inline void writeFile(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

template <class F>
void expectOnlyWsiErrors(const char* what, F&& fn) {
  try {
    fn();
  } catch (const wsi::Error&) {
    // a clear, expected rejection
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FINDING in %s: exception that is not a wsi::Error: %s\n", what, e.what());
    std::abort();
  }
}

}  // namespace wsi::fuzz
