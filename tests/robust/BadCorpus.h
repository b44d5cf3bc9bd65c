#pragma once
// The bad-input corpus of issue 7, generated at test time into the build tree (never committed):
// damaged slides of each backend's formats, odd stacks, malformed JSON, odd paths. See
// BadCorpus.cpp for the list; the expected outcome of each case lives in the tests.
#include <string>

namespace wsi::robust {

// Creates the corpus under `root` unless `root/.complete` exists (under an flock on
// `root`.lock, so parallel test processes do not clash). Returns `root`.
std::string makeBadCorpus(const std::string& root);

// True when the process can read a file whose permissions are 000 (root, CAP_DAC_OVERRIDE):
// the permission cases are then skipped with a message.
bool permissionsIgnored(const std::string& probeDir);

// The raw bytes of a file, and writing bytes to a file (tests and fuzz seeds).
std::string readBytes(const std::string& path);
void writeBytes(const std::string& path, const std::string& bytes);

}  // namespace wsi::robust
