#include "ui/main/Language.h"

#include <QActionGroup>
#include <QApplication>
#include <QCoreApplication>
#include <QFontDatabase>
#include <QLibraryInfo>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QTranslator>

#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"

namespace wsi::ui {
namespace {

const QString kKey = QStringLiteral("language");
const QString kSystem = QStringLiteral("system");

// The translation context of this file's strings.
struct Language {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::Language)
};

// Each language's name in itself (not translated: a user must find their own language).
QString nativeName(const QString& code) {
  if (code == QLatin1String("en")) return QStringLiteral("English");
  if (code == QLatin1String("de")) return QStringLiteral("Deutsch");
  if (code == QLatin1String("zh_CN")) return QStringLiteral("简体中文");
  return code;
}

// Loads the translation of `locale` from the resources into a translator owned by `app`;
// the language loaded ("de", "zh_CN") or an empty string.
QString loadApplication(QApplication& app, const QLocale& locale) {
  auto* translator = new QTranslator(&app);
  // QTranslator tries every UI language of the locale (de_AT → de, zh_Hans_CN → zh_CN).
  if (!translator->load(locale, QStringLiteral("wsistack"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
    delete translator;
    return {};
  }
  QApplication::installTranslator(translator);
  return translator->language();
}

// Qt's own strings (standard dialog buttons, …) when the qtbase translations are installed.
void loadQt(QApplication& app, const QLocale& locale) {
  auto* translator = new QTranslator(&app);
  if (translator->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                       QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QApplication::installTranslator(translator);
  } else {
    delete translator;
  }
}

QMenu* settingsMenu(QMainWindow& window) {
  if (auto* main = qobject_cast<MainWindow*>(&window); main && main->actions() && main->actions()->viewMenu) {
    main->actions()->viewMenu->addSeparator();
    return main->actions()->viewMenu;
  }
  return window.menuBar()->addMenu(Language::tr("&Settings"));
}

}  // namespace

QStringList availableLanguages() {
  return {kSystem, QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("zh_CN")};
}

QString languageSetting() {
  const QString value = QSettings().value(kKey, kSystem).toString();
  return availableLanguages().contains(value) ? value : kSystem;
}

void setLanguageSetting(const QString& language) { QSettings().setValue(kKey, language); }

QString installTranslations(QApplication& app) {
  const QString choice = languageSetting();
  const QLocale locale = choice == kSystem ? QLocale::system() : QLocale(choice);
  QString loaded = loadApplication(app, locale);
  // English, and every language without a translation, gets the English plural forms of the %n
  // strings ("1 pair", "2 pairs"; translations/wsistack_en.ts holds only those).
  if (loaded.isEmpty()) loaded = loadApplication(app, QLocale(QLocale::English));
  if (loaded.isEmpty() || loaded.startsWith(QLatin1String("en"))) return QStringLiteral("en");
  loadQt(app, locale);
  return loaded;
}

QString missingFontMessage(const QString& language, const QStringList& families) {
  if (!language.startsWith(QLatin1String("zh")) || !families.isEmpty()) return {};
  return QStringLiteral(
      "No font for Chinese is installed, so the Chinese text shows as empty boxes. Install the Debian "
      "package fonts-noto-cjk (sudo apt install fonts-noto-cjk) and start WSIStack again, or choose "
      "another language in View > Language.");
}

QString missingFontMessage(const QString& language) {
  if (!language.startsWith(QLatin1String("zh"))) return {};
  return missingFontMessage(language, QFontDatabase::families(QFontDatabase::SimplifiedChinese));
}

void addLanguageMenu(QMainWindow& window) {
  QMenu* menu = settingsMenu(window)->addMenu(Language::tr("&Language"));
  auto* group = new QActionGroup(menu);
  const QString current = languageSetting();
  for (const QString& code : availableLanguages()) {
    QAction* action = menu->addAction(code == kSystem ? Language::tr("System") : nativeName(code));
    action->setCheckable(true);
    action->setChecked(code == current);
    action->setData(code);
    group->addAction(action);
  }
  QObject::connect(group, &QActionGroup::triggered, &window, [&window](QAction* action) {
    const QString code = action->data().toString();
    if (code == languageSetting()) return;
    setLanguageSetting(code);
    QMessageBox::information(&window, Language::tr("Language"),
                             Language::tr("The language will change the next time WSIStack starts."));
  });
}

}  // namespace wsi::ui
