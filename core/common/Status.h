#pragma once
// Algorithmic outcomes are data: every stage result carries a status and a confidence in [0, 1].
#include "core/common/EnumNames.h"

namespace wsi {

enum class StageStatus {
  Ok,        // the stage produced its own estimate
  Fallback,  // the stage could not do better and kept the incoming estimate (flagged)
  Failed,    // no estimate (e.g. unreadable section); the stack goes on
  Skipped,   // not run (disabled or not applicable)
};

template <>
struct EnumNames<StageStatus> {
  static constexpr std::pair<StageStatus, std::string_view> names[] = {{StageStatus::Ok, "ok"},
                                                                       {StageStatus::Fallback, "fallback"},
                                                                       {StageStatus::Failed, "failed"},
                                                                       {StageStatus::Skipped, "skipped"}};
};

}  // namespace wsi
