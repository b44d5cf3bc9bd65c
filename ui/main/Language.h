#pragma once
// The user interface language: German and Simplified Chinese translations are embedded as
// :/i18n/wsistack_<lang>.qm. The choice is stored in QSettings "language" ("system", "en", "de",
// "zh_CN"); "system" (the default) follows QLocale::system(). A change applies at the next start.
#include <QString>
#include <QStringList>

class QApplication;
class QMainWindow;

namespace wsi::ui {

// The stored choice, "system" when none (or an unknown value) is stored.
QString languageSetting();
void setLanguageSetting(const QString& language);
// The codes the menu offers, "system" first.
QStringList availableLanguages();

// Installs the application's and Qt's own translations for the stored language. Call after the
// organisation and application names are set and before any window is created. Returns the
// language actually loaded ("en" when the source strings are used).
QString installTranslations(QApplication& app);

// Adds a Language submenu (System, English, Deutsch, 简体中文) to the window's View menu (or to
// a new Settings menu when the window has none); choosing one stores it.
void addLanguageMenu(QMainWindow& window);

}  // namespace wsi::ui
