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

// For a language whose script none of `families` covers (Chinese without a CJK font): a message
// naming the Debian package to install (fonts-noto-cjk), in English — the missing font could not
// show a translation. Empty when a font is there or the script needs none.
QString missingFontMessage(const QString& language, const QStringList& families);
// The same with the installed font families that cover the language's script.
QString missingFontMessage(const QString& language);

// Adds a Language submenu (System, English, Deutsch, 简体中文) to the window's View menu (or to
// a new Settings menu when the window has none); choosing one stores it.
void addLanguageMenu(QMainWindow& window);

}  // namespace wsi::ui
