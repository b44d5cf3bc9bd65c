#pragma once
// Wires the Register and Results panels into the main window: the panel registers the session's
// included slices around its ROIs, the session takes the result (with the inputs it was computed
// from), the results dock shows the session's result and Dice, and every finished registration is
// autosaved as a project file (nothing lost on a crash) — only when the result belongs to the open
// stack.
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "core/register/StackRegistrar.h"

namespace wsi::ui {

class MainWindow;
class RegisterPanel;
class ResultsPanel;
struct RegistrationInput;

// What Register runs on: the window's included slices in order, its ROIs, and the position of its
// reference slice among them. Empty when no stack is open.
RegistrationInput registrationInput(const MainWindow& window);

class RegistrationDocks : public QObject {
  Q_OBJECT
 public:
  explicit RegistrationDocks(MainWindow& window);

  RegisterPanel* registerPanel() const { return m_register; }
  ResultsPanel* resultsPanel() const { return m_results; }
  // Where the last result was autosaved (empty before the first one).
  const QString& autosavePath() const { return m_autosave; }

 private:
  void onStackOpened();
  void onResult(const std::shared_ptr<const StackRegistration>& result, const std::vector<std::vector<double>>& dice);
  void autosave();

  MainWindow& m_window;
  RegisterPanel* m_register;
  ResultsPanel* m_results;
  QString m_autosave;
};

}  // namespace wsi::ui
