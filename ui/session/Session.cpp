#include "ui/session/Session.h"

#include <QFileInfo>
#include <algorithm>

#include "ui/session/DiceSeries.h"

namespace wsi::ui {
namespace {

bool sameRoiItems(const std::vector<RoiItem>& a, const std::vector<RoiItem>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const RoiItem& x, const RoiItem& y) {
    return x.name == y.name && x.box0 == y.box0 && x.colour == y.colour;
  });
}

bool inStack(const std::vector<std::string>& files, const Stack& stack) {
  for (const std::string& f : files) {
    bool found = false;
    for (size_t i = 0; i < stack.size() && !found; ++i) found = stack.slice(i).path() == f;
    if (!found) return false;
  }
  return true;
}

QString fileName(const std::string& path) { return QFileInfo(QString::fromStdString(path)).fileName(); }

}  // namespace

Session::Session(QObject* parent) : QObject(parent), m_rois(new RoiModel(this)) {
  m_rois->setEditGuard([this] { return mayChangeInputs(); });
  connect(m_rois, &RoiModel::changed, this, &Session::onRoisChanged);
}

int Session::referenceSlice() const {
  if (!m_stack) return -1;
  const auto active = m_stack->activeIndices();
  for (size_t i : active)
    if (!m_referencePath.empty() && m_stack->slice(i).path() == m_referencePath) return static_cast<int>(i);
  return active.empty() ? -1 : static_cast<int>(active.front());
}

RunInputs Session::currentInputs() const {
  RunInputs in;
  in.params = m_params;
  in.rois = rois();
  if (!m_stack) return in;
  const int reference = referenceSlice();
  for (size_t i : m_stack->activeIndices()) {
    if (static_cast<int>(i) == reference) in.reference = static_cast<int>(in.files.size());
    in.files.push_back(m_stack->slice(i).path());
  }
  in.params.reference = in.reference;
  return in;
}

QString Session::staleText() const {
  if (m_staleReasons.empty()) return {};
  QStringList parts;
  for (const StaleReason r : m_staleReasons) {
    switch (r) {
      case StaleReason::Slices: parts << tr("the order or selection of the slices"); break;
      case StaleReason::Reference: parts << tr("the reference slice"); break;
      case StaleReason::Rois: parts << tr("the ROIs"); break;
      case StaleReason::Params: parts << tr("the parameters"); break;
    }
  }
  return tr("This result is out of date: %1 changed since it was computed. Register again to update it.")
      .arg(parts.join(tr(", ", "list separator")));
}

std::vector<RegisteredMasks> Session::lumenMasks() const {
  std::vector<RegisteredMasks> out;
  for (const LumenEntry& e : m_lumen) out.push_back(e.masks);
  return out;
}

bool Session::openStack(std::shared_ptr<const Stack> stack, const std::string& referencePath) {
  if (!confirmStopWork(tr("Opening another stack"))) return false;
  const Loading loading(*this);
  dropResult();
  m_referencePath = referencePath;
  m_stack = std::move(stack);
  m_rois->reset();
  markClean();  // a new stack holds nothing of the user's yet (the parameters stay as they were)
  Q_EMIT stackOpened();
  Q_EMIT stackChanged();
  return true;
}

bool Session::setOrder(const QStringList& paths) {
  if (!m_stack) return false;
  auto stack = std::make_shared<Stack>(*m_stack);
  for (size_t i = 0; i < static_cast<size_t>(paths.size()) && i < stack->size(); ++i)
    for (size_t j = i; j < stack->size(); ++j)
      if (stack->slice(j).path() == paths[static_cast<qsizetype>(i)].toStdString()) {
        stack->move(j, i);
        break;
      }
  bool same = true;
  for (size_t i = 0; i < stack->size() && same; ++i) same = stack->slice(i).path() == m_stack->slice(i).path();
  if (same) return true;
  if (!mayChangeInputs()) return false;
  m_stack = std::move(stack);
  inputsChanged();
  Q_EMIT stackChanged();
  return true;
}

bool Session::setIncluded(int index, bool included) {
  if (!m_stack || index < 0 || index >= static_cast<int>(m_stack->size())) return false;
  if (m_stack->slice(size_t(index)).excluded() == !included) return true;
  if (!mayChangeInputs()) return false;
  auto stack = std::make_shared<Stack>(*m_stack);
  stack->setExcluded(static_cast<size_t>(index), !included);
  m_stack = std::move(stack);
  inputsChanged();
  Q_EMIT stackChanged();
  return true;
}

bool Session::setReferenceSlice(int index) {
  if (!m_stack || index < 0 || index >= static_cast<int>(m_stack->size())) return false;
  const Slice& slice = m_stack->slice(static_cast<size_t>(index));
  if (slice.excluded()) {
    Q_EMIT notice(tr("An excluded slice cannot be the reference: include it first."));
    return false;
  }
  if (index == referenceSlice()) return true;
  if (!mayChangeInputs()) return false;
  m_referencePath = slice.path();
  inputsChanged();
  Q_EMIT notice(tr("Slice %1 is now the reference; the ROIs keep their level-0 coordinates on it.").arg(index + 1));
  Q_EMIT stackChanged();
  return true;
}

void Session::excludeUnreadable(const std::string& path, const QString& error) {
  if (!m_stack) return;
  for (size_t i = 0; i < m_stack->size(); ++i) {
    if (m_stack->slice(i).path() != path || m_stack->slice(i).excluded()) continue;
    if (isRunning(Work::Registration)) {  // its inputs stay; the run reports the slice itself
      Q_EMIT notice(tr("%1 cannot be read: %2").arg(fileName(path), error));
      return;
    }
    const Loading loading(*this);  // the program's doing, not the user's
    auto stack = std::make_shared<Stack>(*m_stack);
    stack->setExcluded(i, true);
    m_stack = std::move(stack);
    updateStale();
    Q_EMIT notice(tr("%1 cannot be read and was excluded from the stack: %2").arg(fileName(path), error));
    Q_EMIT stackChanged();
    return;
  }
}

bool Session::setParams(const RegistrationParams& params) {
  if (Json(params) == Json(m_params)) return true;
  if (!mayChangeInputs()) return false;
  m_params = params;
  inputsChanged();
  Q_EMIT paramsChanged();
  return true;
}

bool Session::setResult(std::shared_ptr<const StackRegistration> result, RunInputs inputs,
                        std::vector<std::vector<double>> truthDice) {
  if (!result) {
    clearResult();
    return true;
  }
  if (!m_stack || !inStack(result->files, *m_stack)) {
    Q_EMIT notice(tr("A registration of another stack finished; its result was dropped."));
    return false;
  }
  const bool hadMasks = !m_lumen.empty();
  m_result = std::move(result);
  m_resultInputs = std::move(inputs);
  m_truthDice = std::move(truthDice);
  m_lumen.clear();  // they were masks of the previous result's frames
  if (hadMasks) Q_EMIT notice(tr("The new result replaces the previous one; its lumen masks were dropped."));
  updateStale();
  updateDice();
  setModified();
  Q_EMIT resultChanged();
  Q_EMIT lumenChanged();
  return true;
}

void Session::clearResult() {
  if (!m_result && m_lumen.empty()) return;
  dropResult();
  setModified();
}

void Session::dropResult() {
  const bool had = m_result || !m_lumen.empty();
  m_result.reset();
  m_resultInputs = {};
  m_truthDice.clear();
  m_lumen.clear();
  updateStale();
  updateDice();
  if (!had) return;
  Q_EMIT resultChanged();
  Q_EMIT lumenChanged();
}

bool Session::setLumen(std::vector<LumenEntry> lumen, const std::shared_ptr<const StackRegistration>& forResult) {
  if (!forResult || forResult != m_result) {
    Q_EMIT notice(tr("Lumen masks made for an earlier result were dropped."));
    return false;
  }
  m_lumen = std::move(lumen);
  updateDice();
  setModified();
  Q_EMIT lumenChanged();
  return true;
}

void Session::setEditedMasks(const std::vector<RegisteredMasks>& masks) {
  if (!m_result) return;
  std::vector<LumenEntry> next;
  for (const RegisteredMasks& m : masks) {
    auto old =
        std::find_if(m_lumen.begin(), m_lumen.end(), [&](const LumenEntry& e) { return e.masks.roiName == m.roiName; });
    LumenEntry e;
    if (old != m_lumen.end()) e = *old;
    else e.origin = MaskOrigin::Drawn;
    const bool changed = old == m_lumen.end() || old->masks.sections.size() != m.sections.size() ||
                         !std::equal(m.sections.begin(), m.sections.end(), old->masks.sections.begin(),
                                     [](const cv::Mat& a, const cv::Mat& b) { return a.data == b.data; });
    e.edited = e.edited || (changed && e.origin != MaskOrigin::Drawn);
    e.masks = m;
    next.push_back(std::move(e));
  }
  m_lumen = std::move(next);
  updateDice();
  setModified();
  Q_EMIT lumenChanged();
}

void Session::setWorkRunning(Work work, bool running, std::function<void()> cancel) {
  if (running) m_work[work] = RunningWork{std::move(cancel), false};
  else m_work.erase(work);
  Q_EMIT workChanged();
}

QStringList Session::runningWork() const {
  QStringList out;
  for (const auto& [work, state] : m_work) {
    switch (work) {
      case Work::Registration: out << tr("a registration"); break;
      case Work::Segmentation: out << tr("the lumen segmentation"); break;
      case Work::MaskImport: out << tr("a mask import"); break;
    }
  }
  return out;
}

bool Session::confirmStopWork(const QString& action) {
  const bool allAsked = std::all_of(m_work.begin(), m_work.end(), [](const auto& w) { return w.second.stopAsked; });
  if (allAsked) return true;
  const QString question =
      tr("%1 is running. %2 cancels it. Go on?").arg(runningWork().join(tr(", ", "list separator")), action);
  if (!m_askStop || !m_askStop(question)) return false;
  for (auto& [work, state] : m_work) {
    state.stopAsked = true;
    if (state.cancel) state.cancel();
  }
  return true;
}

bool Session::mayChangeInputs() {
  const auto it = m_work.find(Work::Registration);
  if (m_loading || it == m_work.end() || it->second.stopAsked) return true;
  const QString question =
      tr("A registration is running on the current slices, reference, ROIs and parameters. "
         "Cancel it to make this change?");
  if (!m_askStop || !m_askStop(question)) return false;
  it->second.stopAsked = true;
  if (it->second.cancel) it->second.cancel();
  return true;
}

void Session::onRoisChanged() {
  Q_EMIT roisChanged();
  const std::vector<RoiItem>& now = m_rois->items();
  if (sameRoiItems(now, m_roiSnapshot)) return;  // e.g. the reference slice's size arrived
  m_roiSnapshot = now;
  inputsChanged();
}

void Session::inputsChanged() {
  setModified();
  updateStale();
}

void Session::updateStale() {
  std::vector<StaleReason> reasons;
  if (m_result) reasons = inputDifferences(m_resultInputs, currentInputs());
  if (reasons == m_staleReasons) return;
  m_staleReasons = std::move(reasons);
  Q_EMIT staleChanged();
}

void Session::updateDice() {
  m_dice = diceSeries(m_lumen, m_truthDice, m_result ? m_result->rois : std::vector<RoiSpec>{});
  Q_EMIT diceChanged();
}

void Session::markClean() {
  if (!m_modified) return;
  m_modified = false;
  Q_EMIT modifiedChanged(false);
}

void Session::setModified() {
  if (m_loading > 0 || m_modified) return;
  m_modified = true;
  Q_EMIT modifiedChanged(true);
}

}  // namespace wsi::ui
