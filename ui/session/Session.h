#pragma once
// The one model of a WSIStack session. Every panel reads it and changes it through it: the stack
// (order, exclusions), the reference slice, the ROIs (a RoiModel with its undo history), the
// registration parameters, the last result with the inputs it was computed from, the lumen masks of
// that result (where they came from, whether edited) and the Dice series derived from them — plus
// one "modified" flag and what is running.
//
// Rules kept here and nowhere else:
// - A result remembers its inputs (RunInputs). When the slices' order or selection, the reference,
//   the ROIs or the parameters change, it is marked stale (staleReasons()); undoing the change makes
//   it current again. Opening another stack drops it with its masks.
// - While a registration runs, changing its inputs first asks (AskStop) whether to cancel it; "no"
//   refuses the change (the command returns false). Opening another stack asks while any work runs.
// - A result whose slices are not in the open stack (its run belonged to another stack) is dropped;
//   lumen masks made for another result than the current one are dropped.
// - Changes made inside a Loading scope (opening a stack or a project) do not mark the session modified.
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "core/io/Stack.h"
#include "ui/roi/RoiModel.h"
#include "ui/session/SessionTypes.h"

namespace wsi::ui {

enum class Work { Registration, Segmentation, MaskImport };

class Session : public QObject {
  Q_OBJECT
 public:
  // Asked before running work is cancelled; `question` says what and why. True = cancel it.
  using AskStop = std::function<bool(const QString& question)>;

  explicit Session(QObject* parent = nullptr);

  // --- reading ---
  std::shared_ptr<const Stack> stack() const { return m_stack; }
  // The included slice chosen as reference, else the first included one; -1 when none.
  int referenceSlice() const;
  RoiModel* roiModel() const { return m_rois; }
  std::vector<RoiSpec> rois() const { return m_rois->specs(); }
  const RegistrationParams& params() const { return m_params; }
  // What a registration would run on now (params.reference set to the reference's position).
  RunInputs currentInputs() const;
  std::shared_ptr<const StackRegistration> result() const { return m_result; }
  const RunInputs& resultInputs() const { return m_resultInputs; }
  // Dice of the generator's true masks for the result ([roi][k]); empty without ground truth.
  const std::vector<std::vector<double>>& truthDice() const { return m_truthDice; }
  bool isStale() const { return !m_staleReasons.empty(); }
  const std::vector<StaleReason>& staleReasons() const { return m_staleReasons; }  // inputDifferences()
  QString staleText() const;  // translated sentence, empty when current
  const std::vector<LumenEntry>& lumen() const { return m_lumen; }
  std::vector<RegisteredMasks> lumenMasks() const;
  const std::vector<DiceSeries>& dice() const { return m_dice; }  // masks' series, then the truth's
  bool isModified() const { return m_modified; }

  // --- the stack (false: refused or invalid) ---
  // Replaces the stack (null: none); ROIs, result and masks go. Asks first while work runs.
  bool openStack(std::shared_ptr<const Stack> stack, const std::string& referencePath = {});
  bool setOrder(const QStringList& paths);  // paths in the new order (a permutation)
  bool setIncluded(int index, bool included);
  bool setReferenceSlice(int index);
  // A slice that cannot be read: excluded (without asking, not a user change) and reported.
  void excludeUnreadable(const std::string& path, const QString& error);

  bool setParams(const RegistrationParams& params);

  // --- results ---
  // A finished registration of `inputs`. Dropped (false) when its slices are not in the open stack.
  bool setResult(std::shared_ptr<const StackRegistration> result, RunInputs inputs,
                 std::vector<std::vector<double>> truthDice = {});
  void clearResult();
  // Masks for `forResult` (segmented, imported, loaded). Dropped (false) when that is not the result.
  bool setLumen(std::vector<LumenEntry> lumen, const std::shared_ptr<const StackRegistration>& forResult);
  // The masks after an edit in the alignment check: entries whose pixels changed become edited.
  void setEditedMasks(const std::vector<RegisteredMasks>& masks);

  // --- running work ---
  void setWorkRunning(Work work, bool running, std::function<void()> cancel = {});
  bool isRunning(Work work) const { return m_work.count(work) > 0; }
  bool anyRunning() const { return !m_work.empty(); }
  QStringList runningWork() const;  // translated names
  // While work runs: asks whether to cancel it (and cancels on yes). True when nothing runs.
  bool confirmStopWork(const QString& action);
  void setAskStop(AskStop ask) { m_askStop = std::move(ask); }

  // --- modified ---
  void markClean();
  void setModified();
  // Changes inside this scope (opening a stack or a project) are not user changes.
  class Loading {
   public:
    explicit Loading(Session& s) : m_session(s) { ++m_session.m_loading; }
    ~Loading() { --m_session.m_loading; }
    Loading(const Loading&) = delete;
    Loading& operator=(const Loading&) = delete;

   private:
    Session& m_session;
  };

 Q_SIGNALS:
  void stackOpened();   // another stack (or none) replaced the previous one
  void stackChanged();  // opened, reordered, a slice excluded or included, another reference
  void roisChanged();
  void paramsChanged();
  void resultChanged();  // a new result, restored, dropped or cleared
  void staleChanged();
  void lumenChanged();  // made, imported, edited, dropped
  void diceChanged();
  void modifiedChanged(bool modified);
  void workChanged();
  void notice(const QString& message);  // for the status bar

 private:
  bool mayChangeInputs();
  void onRoisChanged();
  void inputsChanged();
  void updateStale();
  void updateDice();
  void dropResult();

  std::shared_ptr<const Stack> m_stack;
  std::string m_referencePath;  // chosen reference; empty: the first included slice
  RoiModel* m_rois;
  std::vector<RoiItem> m_roiSnapshot;  // the ROIs last seen (a changed() without a change is ignored)
  RegistrationParams m_params;
  std::shared_ptr<const StackRegistration> m_result;
  RunInputs m_resultInputs;
  std::vector<std::vector<double>> m_truthDice;
  std::vector<StaleReason> m_staleReasons;
  std::vector<LumenEntry> m_lumen;
  std::vector<DiceSeries> m_dice;
  struct RunningWork {
    std::function<void()> cancel;
    bool stopAsked = false;  // the user agreed to cancel it: no second question while it winds down
  };
  std::map<Work, RunningWork> m_work;
  bool m_modified = false;
  int m_loading = 0;
  AskStop m_askStop;
};

}  // namespace wsi::ui
