#pragma once
// The kind of map a pose is solved as: the whole-tissue refinement's (PoseRefine) and the
// stack-level solution's (PoseGraph).
#include <string_view>
#include <utility>

#include "core/common/EnumNames.h"

namespace wsi {

enum class PoseModel { Rigid, Affine };
template <>
struct EnumNames<PoseModel> {
  static constexpr std::pair<PoseModel, std::string_view> names[] = {{PoseModel::Rigid, "rigid"},
                                                                     {PoseModel::Affine, "affine"}};
};

}  // namespace wsi
