#pragma once
// Shared by the robustness tests: the corpus, the outcome of a call as text, the case table.
#include <functional>
#include <string>

namespace wsi::robust {

// The generated corpus root (WSI_ROBUST_CORPUS_DIR), created on first use.
const std::string& corpus();
std::string corpusPath(const std::string& relative);

// Runs `fn`: "ok", or "<ExceptionType>: <what()>" (IoError, UsageError, Cancelled, std::exception).
std::string outcomeOf(const std::function<void()>& fn);

// Records one row of the table printed at the end of the run ("case | outcome").
void recordCase(const std::string& name, const std::string& outcome);

// A fresh scratch folder under WSI_TEST_TMP_DIR.
std::string scratchDir(const std::string& name);

}  // namespace wsi::robust
