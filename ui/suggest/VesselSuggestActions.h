#pragma once
// Edit ▸ Suggest Vessels (Ctrl+Shift+V): core/vessel's suggestion on the reference slice, run on a
// worker with a progress line and Cancel in the status bar; the candidates are drawn over the slide
// as dashed boxes (SuggestionOverlay) where ✓ makes one an ROI (through the ROI model, so it is
// undoable and the session's edit guard applies) and ✕ dismisses it; Edit ▸ Dismiss Suggestions
// clears them all; Edit ▸ Suggestion Settings… sets what it looks for (SuggestSettingsDialog).
// Opening another stack cancels a run and drops the suggestions. Created once in app/gui/main.cpp.
#include <QObject>
#include <QPointer>
#include <QString>
#include <string>

#include "core/vessel/VesselSuggest.h"

class QAction;
class QLabel;
class QProgressBar;
class QPushButton;
class QWidget;

namespace wsi::ui {

class CoreJob;
class MainWindow;
class SlideView;
class SuggestionOverlay;

class VesselSuggestActions : public QObject {
  Q_OBJECT
 public:
  explicit VesselSuggestActions(MainWindow& window);
  ~VesselSuggestActions() override;

  void suggest();  // on the reference slice (shown first)
  void cancel();
  bool isRunning() const;
  // Makes suggestion `index` an ROI with its box; false when the ROI model refused it.
  bool accept(int index);
  void dismiss(int index);
  void dismissAll();
  void editSettings();  // Edit ▸ Suggestion Settings… (SuggestSettingsDialog), remembered

  SuggestionOverlay* overlay() const { return m_overlay; }
  QAction* suggestAction() const { return m_suggest; }
  QAction* dismissAction() const { return m_dismiss; }
  QAction* settingsAction() const { return m_settings; }
  QPushButton* cancelButton() const { return m_cancel; }
  QString statusText() const;

 Q_SIGNALS:
  void finished();  // after every run: suggestions, none, an error or a cancel

 private:
  void createStatusWidget();
  void onResult(const SuggestResult& result);
  void end(const QString& message);
  void updateShown();
  void updateState();

  MainWindow& m_window;
  QPointer<SlideView> m_view;  // may go first when the window closes
  SuggestionOverlay* m_overlay;
  CoreJob* m_job;
  QAction* m_suggest = nullptr;
  QAction* m_dismiss = nullptr;
  QAction* m_settings = nullptr;
  QWidget* m_statusWidget = nullptr;
  QLabel* m_label = nullptr;
  QProgressBar* m_progress = nullptr;
  QPushButton* m_cancel = nullptr;
  QString m_lastMessage;
  std::string m_slicePath;  // the slide the suggestions were made on
  int m_runGeneration = 0;  // a new stack invalidates the running run's result
};

}  // namespace wsi::ui
