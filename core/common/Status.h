#pragma once
// Algorithmic outcomes are data: every stage result carries a status and a confidence in [0, 1].
#include <string>

namespace wsi {

enum class StageStatus {
  Ok,        // the stage produced its own estimate
  Fallback,  // the stage could not do better and kept the incoming estimate (flagged)
  Failed,    // no estimate (e.g. unreadable section); the stack goes on
  Skipped,   // not run (disabled or not applicable)
};

inline const char* toString(StageStatus s) {
  switch (s) {
    case StageStatus::Ok: return "ok";
    case StageStatus::Fallback: return "fallback";
    case StageStatus::Failed: return "failed";
    case StageStatus::Skipped: return "skipped";
  }
  return "unknown";
}

}  // namespace wsi
