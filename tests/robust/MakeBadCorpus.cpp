// wsistack_bad_corpus DIR: writes the bad-input corpus (BadCorpus.h) for the CLI test scripts.
#include <cstdio>
#include <exception>

#include "tests/robust/BadCorpus.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: wsistack_bad_corpus DIR\n");
    return 2;
  }
  try {
    std::printf("corpus: %s\n", wsi::robust::makeBadCorpus(argv[1]).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wsistack_bad_corpus: %s\n", e.what());
    return 1;
  }
  return 0;
}
