#pragma once
// File ▸ Export… (enabled while the window has a registration) and File ▸ Save Screenshot of View…
// (a PNG of the slide view). Created by one line in app/gui/main.cpp; owned by the window.
#include <QObject>
#include <QString>
#include <memory>

#include "core/export/Export.h"

class QAction;

namespace wsi::ui {

class MainWindow;

class ExportActions : public QObject {
  Q_OBJECT
 public:
  explicit ExportActions(MainWindow& window);

  QAction* exportAction() const { return m_export; }
  QAction* screenshotAction() const { return m_screenshot; }
  // What the dialog exports: the session's result (with the parameters it ran with) and its lumen
  // masks; null without a result.
  std::shared_ptr<const ExportInput> currentInput() const;
  // Writes a PNG of the slide view to `path` (".part" then rename); false with nothing left on failure.
  bool saveScreenshot(const QString& path) const;

 private:
  void openDialog();
  void askScreenshot();

  MainWindow& m_window;
  QAction* m_export;
  QAction* m_screenshot;
};

}  // namespace wsi::ui
