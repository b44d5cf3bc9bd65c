#pragma once
// Help ▸ User Guide (F1; docs/user-guide.md with its screenshots, shown in the application) and
// Help ▸ About WSIStack / About Qt. The guide is looked up where the package installs it
// (share/doc/wsistack next to the program), then in the source tree the program was built from.
#include <QDialog>
#include <QString>

class QMainWindow;
class QTextBrowser;

namespace wsi::ui {

// The user guide's path, empty when it is nowhere to be found.
QString userGuidePath();
// "WSIStack 0.1.0" and the versions of the libraries it runs on (for About and bug reports).
QString aboutText();

class GuideDialog : public QDialog {
  Q_OBJECT
 public:
  explicit GuideDialog(const QString& path, QWidget* parent = nullptr);
  QTextBrowser* browser() const { return m_browser; }

 private:
  QTextBrowser* m_browser;
};

// Adds the Help menu to `window`'s menu bar.
void addHelpMenu(QMainWindow& window);

}  // namespace wsi::ui
