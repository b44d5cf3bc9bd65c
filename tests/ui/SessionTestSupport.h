#pragma once
// Test shorthands for putting a hand-made result and masks into a window's session the way the
// application does: the result's slides are opened as the stack when the window has none, the
// result counts as computed from the session's current inputs.
#include <algorithm>
#include <memory>
#include <vector>

#include "core/io/Stack.h"
#include "core/metrics/GroundTruth.h"
#include "ui/main/MainWindow.h"
#include "ui/session/Session.h"

namespace wsi::ui::sessiontest {

inline bool attachResult(MainWindow& w, std::shared_ptr<const StackRegistration> reg,
                         std::vector<std::vector<double>> truthDice = {}) {
  Session& s = *w.session();
  if (!reg) {
    s.clearResult();
    return true;
  }
  if (!s.stack()) {
    const Session::Loading loading(s);
    s.openStack(std::make_shared<Stack>(Stack::openFiles(reg->files, false)),
                reg->files.at(size_t(std::max(0, reg->reference))));
    std::vector<RoiItem> items;
    for (const RoiSpec& r : reg->rois)
      items.push_back({QString::fromStdString(r.name), QRect(r.box0.x, r.box0.y, r.box0.width, r.box0.height), {}});
    s.roiModel()->reset(items);
  }
  RunInputs inputs = s.currentInputs();
  return s.setResult(std::move(reg), inputs, std::move(truthDice));
}

// A generated stack's true transforms as a registration of every vessel (complete: sizes, statuses, pairs).
inline std::shared_ptr<StackRegistration> registrationFromTruth(const GroundTruth& truth) {
  auto reg = std::make_shared<StackRegistration>();
  for (const auto& v : truth.vessels) reg->rois.push_back({v.id, v.roi});
  for (size_t i = 0; i < truth.sections.size(); ++i) {
    reg->files.push_back(truth.sections[i].file);
    reg->wholeToRef.push_back(truth.trueToRef(int(i), 0));
    reg->sliceStatus.push_back(StageStatus::Ok);
    reg->sizes0.emplace_back(1024, 1024);
  }
  reg->regionalToRef.assign(reg->rois.size(), reg->wholeToRef);
  reg->finalToRef = reg->regionalToRef;
  for (int k = 0; k + 1 < int(truth.sections.size()); ++k) {
    PairReport p;
    p.fixed = k;
    p.moving = k + 1;
    p.regional.resize(reg->rois.size());
    reg->pairs.push_back(p);
  }
  return reg;
}

inline bool attachMasks(MainWindow& w, const std::vector<RegisteredMasks>& masks,
                        MaskOrigin origin = MaskOrigin::Segmented) {
  std::vector<LumenEntry> lumen;
  for (const RegisteredMasks& m : masks) lumen.push_back({m, origin, false, {}});
  return w.session()->setLumen(std::move(lumen), w.session()->result());
}

}  // namespace wsi::ui::sessiontest
