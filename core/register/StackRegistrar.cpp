#include "core/register/StackRegistrar.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

#include <opencv2/core/utility.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/io/SlideFactory.h"
#include "core/register/FineStage.h"
#include "core/register/PoseGraph.h"

namespace wsi {

std::vector<std::string> RegistrationParams::validate() const {
  std::vector<std::string> out;
  check::range(out, "reference", reference, 0, 1 << 20);
  check::range(out, "minWholeTissueConfidence", minWholeTissueConfidence, 0.0, 1.0);
  check::nested(out, "wholeTissue", wholeTissue.validate());
  check::nested(out, "regional", regional.validate());
  check::nested(out, "fine", fine.validate());
  check::nested(out, "stack", stack.validate());
  check::nested(out, "tissueCheck", tissueCheck.validate());
  return out;
}

std::vector<std::string> RegistrationParams::notes() const {
  std::vector<std::string> out;
  if (stack.skipPairs && !regionalEnabled)
    out.push_back("stack.skipPairs: no effect without the regional stage (the stack-level solution is over ROI pairs)");
  // The check is on by default: only a setting the user changed is worth a note.
  if ((fine.enabled || !regionalEnabled) && Json(tissueCheck) != Json(TissueCheckParams{}))
    out.push_back(std::string("tissueCheck: no effect ") +
                  (regionalEnabled ? "with the fine stage on (the result is then the affine fit it would check)"
                                   : "without the regional stage (it checks the ROI results)"));
  return out;
}

std::vector<std::string> StackParams::validate() const {
  std::vector<std::string> out;
  check::range(out, "skipLevels", skipLevels, 1, 8);
  check::range(out, "skipWeight", skipWeight, 0.0, 10.0);
  check::range(out, "robustScalePx", robustScalePx, 0.1, 100.0);
  check::range(out, "flagResidualPx", flagResidualPx, 0.1, 1000.0);
  return out;
}

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A slice opened and prepared for whole-tissue work. Only the two slices of the current pair are
// held, so memory does not grow with the stack.
struct Loaded {
  int index = -1;
  SlidePtr slide;
  PreparedSlice prepared;
  std::vector<LevelImages> roiImages;  // [roi] its regional level images, kept for the next pair
};

Loaded load(const StackRegistration& out, int index, const RegistrationParams& params, Progress& progress) {
  Loaded l;
  l.index = index;
  l.slide = openSlide(out.files[index]);
  l.prepared = prepareSlice(*l.slide, params.wholeTissue, progress);
  return l;
}

StageStatus worst(StageStatus a, StageStatus b) { return int(a) >= int(b) ? a : b; }

// `body(r)` for every ROI r. ROIs are independent: registered in parallel (OpenCV runs the stages'
// own loops serially then); one ROI runs directly, so that the stages' own parallel loops (SIFT,
// proposals) use the cores. The first exception is rethrown once all have run.
template <class Body>
void forEachRoi(size_t rois, const Body& body) {
  std::vector<std::exception_ptr> errors(rois);
  auto run = [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      try {
        body(size_t(r));
      } catch (...) {
        errors[r] = std::current_exception();
      }
    }
  };
  if (rois > 1) cv::parallel_for_(cv::Range(0, int(rois)), run);
  else run(cv::Range(0, int(rois)));
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// The stack-level solution replaces the chain's final placements: rigid ones, or with the fine stage
// on, affine ones (each skip pair then gets the fine stage too).
bool stackLevel(const RegistrationParams& p) { return p.stack.skipPairs && p.regionalEnabled; }

class Chain {
 public:
  Chain(StackRegistration& out, const RegistrationParams& params, Progress& progress)
      : m_out(out), m_params(params), m_progress(progress) {}

  // Registers slices reference+step, reference+2·step, … each onto the last readable one.
  void run(const Loaded& reference, int step) {
    Loaded fixed = reference;
    Loaded previous;  // the slice before `fixed` in this direction: the skip pair's fixed slice
    const int n = int(m_out.files.size());
    for (int i = reference.index + step; i >= 0 && i < n; i += step) {
      m_progress.report(ProgressStage::Register, m_pairsDone++, n - 1,
                        "slice " + std::to_string(i + 1) + " of " + std::to_string(n));
      PairReport pair;
      pair.fixed = fixed.index;
      pair.moving = i;
      const auto t0 = std::chrono::steady_clock::now();
      Loaded moving;
      try {
        moving = load(m_out, i, m_params, m_progress);
        m_out.sizes0[i] = moving.slide->levelSize(0);
      } catch (const IoError& e) {
        failSlice(pair, e.what());
        continue;
      }
      pair.prepareSeconds = since(t0);
      try {
        registerPair(fixed, moving, pair);
      } catch (const IoError& e) {
        // A slice that became unreadable during its pair (e.g. truncated while open) fails the pair;
        // when the broken file is the fixed one, the chain goes on from the readable moving slice.
        const bool fixedBroken = e.subject() == m_out.files[fixed.index];
        failSlice(pair, e.what());
        if (fixedBroken) fixed = std::move(moving), previous = Loaded();
        continue;
      }
      if (previous.index >= 0) registerSkipPair(previous, moving, pair);
      m_out.pairs.push_back(std::move(pair));
      if (stackLevel(m_params)) previous = std::move(fixed);
      fixed = std::move(moving);
    }
  }

 private:
  void failSlice(PairReport& pair, const std::string& why) {
    const int i = pair.moving, f = pair.fixed;
    m_out.sliceStatus[i] = StageStatus::Failed;
    m_out.wholeToRef[i] = m_out.wholeToRef[f];
    for (size_t r = 0; r < m_out.rois.size(); ++r)
      m_out.regionalToRef[r][i] = m_out.finalToRef[r][i] = m_out.finalToRef[r][f];
    pair.status = StageStatus::Failed;
    pair.message = why;
    m_out.pairs.push_back(std::move(pair));
  }

  void registerPair(const Loaded& fixed, Loaded& moving, PairReport& pair) {
    const int f = fixed.index, m = moving.index;
    pair.whole = alignWholeTissue(fixed.prepared, moving.prepared, m_params.wholeTissue, m_progress);
    // A failed whole-tissue search keeps the fixed slice's placement (identity between them), flagged.
    const Transform w = pair.whole.status == StageStatus::Failed ? Transform::Identity() : pair.whole.movingToFixed;
    pair.status = pair.whole.status == StageStatus::Failed ? StageStatus::Fallback : pair.whole.status;
    if (pair.whole.status == StageStatus::Ok && pair.whole.confidence < m_params.minWholeTissueConfidence) {
      pair.status = StageStatus::Fallback;
      pair.lowWholeConfidence = true;
      pair.message = "low whole-tissue confidence (" + std::to_string(pair.whole.confidence) +
                     "): no clearly best rotation; check this pair";
    }
    m_out.wholeToRef[m] = compose(m_out.wholeToRef[f], w);
    const size_t rois = m_out.rois.size();
    pair.regional.resize(m_params.regionalEnabled ? rois : 0);
    pair.fine.resize(rois);
    pair.tissue.resize(rois);
    moving.roiImages.resize(rois);
    forEachRoi(rois, [&](size_t r) { registerRoi(fixed, moving, w, r, pair); });
    for (const auto& rr : pair.regional) pair.status = worst(pair.status, rr.status);
  }

  // The moving slice once more, onto `before` (two back in the chain), from its chain placement and
  // on the finest levels only: an edge of the stack-level solution (solveStack).
  void registerSkipPair(const Loaded& before, const Loaded& moving, PairReport& pair) {
    RegionalParams p = m_params.regional;
    p.levels = std::min(p.levels, m_params.stack.skipLevels);
    pair.stack.assign(m_out.rois.size(), StackCheck());
    forEachRoi(m_out.rois.size(), [&](size_t r) {
      RegionalInput in;
      in.fixed = {before.slide.get(), m_out.finalToRef[r][before.index], before.prepared.stain,
                  r < before.roiImages.size() ? &before.roiImages[r] : nullptr};
      // The moving slice is rendered afresh: its own pair's images would tie the skip pair to that
      // pair's measurement (measured: the joint solution then gained nothing).
      in.moving = {moving.slide.get(), m_out.finalToRef[r][moving.index], moving.prepared.stain, nullptr};
      in.roi0 = m_out.rois[r].box0;
      in.refSize0 = m_out.sizes0[m_out.reference];
      in.checkBox = false;
      const RegionalResult skip = registerRegion(in, p, m_progress);
      StackCheck c;
      c.skipFixed = before.index;
      c.skipStatus = skip.status;
      c.skipToRef = skip.movingToRef;
      c.skipSeconds = skip.seconds;
      if (m_params.fine.enabled && skip.status == StageStatus::Ok) {
        const FineResult fine = fineStage(before, moving, skip.movingToRef, r, c.skipToRef);
        c.skipFineStatus = fine.status;
        c.skipSeconds += fine.seconds;
      }
      pair.stack[r] = c;
    });
  }

  void registerRoi(const Loaded& fixed, Loaded& moving, const Transform& w, size_t r, PairReport& pair) {
    const int f = fixed.index, m = moving.index;
    const cv::Rect& box = m_out.rois[r].box0;
    const Transform incoming = compose(m_out.finalToRef[r][f], w);
    Transform regional = incoming;
    if (m_params.regionalEnabled) {
      RegionalInput in;
      in.fixed = {fixed.slide.get(), m_out.finalToRef[r][f], fixed.prepared.stain,
                  r < fixed.roiImages.size() ? &fixed.roiImages[r] : nullptr};
      in.moving = {moving.slide.get(), incoming, moving.prepared.stain, nullptr};
      in.roi0 = box;
      in.refSize0 = m_out.sizes0[m_out.reference];
      pair.regional[r] = registerRegion(in, m_params.regional, m_progress);
      moving.roiImages[r] = std::move(pair.regional[r].movingImages);
      regional = pair.regional[r].movingToRef;
    }
    m_out.regionalToRef[r][m] = regional;
    pair.fine[r] = fineStage(fixed, moving, regional, r, m_out.finalToRef[r][m]);
    if (m_params.regionalEnabled && !m_params.fine.enabled && pair.regional[r].status == StageStatus::Ok)
      checkRoi(fixed, moving, regional, r, pair);
  }

  // The tissue check of a rigid result (core/register/TissueCheck.h); a flag is a note on the ROI's
  // regional result, as the box check's is.
  void checkRoi(const Loaded& fixed, const Loaded& moving, const Transform& regional, size_t r, PairReport& pair) {
    const FineGate gate{&m_params.regional, fixed.prepared.stain, moving.prepared.stain};
    TissueCheck& c = pair.tissue[r];
    c = checkTissue(*fixed.slide, m_out.finalToRef[r][fixed.index], *moving.slide, regional, m_out.rois[r].box0,
                    m_params.fine, m_params.tissueCheck, m_progress, gate);
    if (!c.flagged) return;
    RegionalResult& rr = pair.regional[r];
    LevelResult note;
    note.level = -1;
    note.status = StageStatus::Fallback;
    note.issue = LevelIssue::TissueMoves;
    note.message = c.message;
    rr.levels.push_back(note);
    rr.status = StageStatus::Fallback;
    rr.confidence = std::min(rr.confidence, 0.05);
  }

  // ROI r's fine stage of `moving` (at `regional`) onto `fixed` (at its final placement), with the
  // stain gate; `placed`: the placement it gives, the regional one when it is not Ok.
  FineResult fineStage(const Loaded& fixed, const Loaded& moving, const Transform& regional, size_t r,
                       Transform& placed) const {
    const cv::Rect& box = m_out.rois[r].box0;
    const FineGate gate{&m_params.regional, fixed.prepared.stain, moving.prepared.stain};
    FineResult fine = runFineStage(*fixed.slide, m_out.finalToRef[r][fixed.index], *moving.slide, regional, box,
                                   m_params.fine, m_progress, gate);
    placed = fine.status == StageStatus::Ok ? compose(fineToLevel0(fine, box), regional) : regional;
    return fine;
  }

  StackRegistration& m_out;
  const RegistrationParams& m_params;
  Progress& m_progress;
  int m_pairsDone = 0;
};

// The ROI's reference-frame points at which pairs are compared: its centre and the corners of its
// central half, where the vessel is (the outer corners would let rotation noise, which the vessel
// hardly sees, decide the solution).
std::vector<cv::Point2d> roiPoints(const cv::Rect& b) {
  const double cx = b.x + b.width / 2.0, cy = b.y + b.height / 2.0, hx = b.width / 4.0, hy = b.height / 4.0;
  return {{cx, cy}, {cx - hx, cy - hy}, {cx + hx, cy - hy}, {cx - hx, cy + hy}, {cx + hx, cy + hy}};
}

// Every ROI's placements solved over its consecutive and skip pairs (core/register/PoseGraph.h);
// a pair left far from the solution is flagged. Tolerances scale with the ROI's base level: a box
// registered at downsample 2^b is only that precise.
void solveStack(StackRegistration& out, const RegistrationParams& params) {
  for (size_t r = 0; r < out.rois.size(); ++r) {
    std::vector<Transform>& placement = out.finalToRef[r];
    std::vector<PoseEdge> edges;
    std::vector<std::pair<PairReport*, bool>> owner;  // the pair each edge came from; true = its skip edge
    bool anySkip = false;
    for (PairReport& p : out.pairs) {
      if (p.status == StageStatus::Failed) continue;
      edges.push_back({p.fixed, p.moving, Transform(placement[p.fixed].inverse() * placement[p.moving]), 1.0});
      owner.push_back({&p, false});
      if (r < p.stack.size() && p.stack[r].skipStatus == StageStatus::Ok) {
        const StackCheck& c = p.stack[r];
        edges.push_back({c.skipFixed, p.moving, Transform(placement[c.skipFixed].inverse() * c.skipToRef),
                         params.stack.skipWeight});
        owner.push_back({&p, true});
        anySkip = true;
      }
    }
    if (!anySkip) continue;  // a chain alone is its own solution
    const double unit = std::ldexp(1.0, roiBaseLevel(out.rois[r].box0, params.regional.maxRoiSide));
    // With the fine stage the placements are affine and stay so; the regional ones are then the chain's.
    const PoseModel model = params.fine.enabled ? PoseModel::Affine : PoseModel::Rigid;
    const PoseGraphResult g = solvePoseGraph(placement, out.reference, edges, roiPoints(out.rois[r].box0),
                                             params.stack.robustScalePx * unit, 10, model);
    placement = g.toRef;
    if (model == PoseModel::Rigid) out.regionalToRef[r] = g.toRef;
    for (size_t k = 0; k < edges.size(); ++k) {
      PairReport& p = *owner[k].first;
      if (p.stack.size() <= r) p.stack.resize(out.rois.size());  // the first pair of a direction has no skip pair
      StackCheck& c = p.stack[r];
      (owner[k].second ? c.skipResidualPx : c.residualPx) = g.edgeResidual[k];
    }
    for (PairReport& p : out.pairs) {
      if (r >= p.stack.size() || r >= p.regional.size() || p.stack[r].residualPx <= params.stack.flagResidualPx * unit)
        continue;
      LevelResult note;
      note.level = -1;
      note.status = StageStatus::Fallback;
      note.issue = LevelIssue::Inconsistent;
      char text[160];
      std::snprintf(text, sizeof text, "disagrees with the skip pairs by %.1f px; the stack-level placement was kept",
                    p.stack[r].residualPx);
      note.message = text;
      p.regional[r].levels.push_back(note);
      p.regional[r].status = StageStatus::Fallback;
      if (p.status == StageStatus::Ok) p.status = StageStatus::Fallback;
    }
  }
}

void checkInputs(const std::vector<std::string>& files, const std::vector<RoiSpec>& rois,
                 const RegistrationParams& params, cv::Size refSize) {
  for (const auto& roi : rois) {
    const cv::Rect clipped = roi.box0 & cv::Rect(cv::Point(0, 0), refSize);
    if (roi.box0.width <= 0 || roi.box0.height <= 0) throw UsageError("ROI " + roi.name, "the box has zero area");
    if (clipped.area() < roi.box0.area())
      throw UsageError("ROI " + roi.name, "the box lies (partly) outside the reference slice " +
                                              files[params.reference] + " (" + std::to_string(refSize.width) + " x " +
                                              std::to_string(refSize.height) + " px)");
  }
}

}  // namespace

StackRegistration registerStack(const std::vector<std::string>& files, const std::vector<RoiSpec>& rois,
                                const RegistrationParams& params, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (files.empty()) throw UsageError("stack", "no slices to register");
  check::throwIfInvalid(params.validate(), "parameters");
  if (params.reference >= int(files.size()))
    throw UsageError("reference", "slice " + std::to_string(params.reference) + " does not exist (stack has " +
                                      std::to_string(files.size()) + ")");
  StackRegistration out;
  out.reference = params.reference;
  out.files = files;
  out.rois = rois;
  const size_t n = files.size();
  out.sizes0.assign(n, cv::Size());
  out.wholeToRef.assign(n, Transform::Identity());
  out.regionalToRef.assign(rois.size(), std::vector<Transform>(n, Transform::Identity()));
  out.finalToRef = out.regionalToRef;
  out.sliceStatus.assign(n, StageStatus::Ok);

  const Loaded reference = load(out, params.reference, params, progress);  // IoError propagates
  out.sizes0[params.reference] = reference.slide->levelSize(0);
  checkInputs(files, rois, params, out.sizes0[params.reference]);
  Chain chain(out, params, progress);
  chain.run(reference, +1);
  chain.run(reference, -1);
  if (stackLevel(params)) solveStack(out, params);
  progress.report(ProgressStage::Register, int(n) - 1, int(n) - 1, "done");
  out.seconds = since(t0);
  return out;
}

}  // namespace wsi
