// The German and Simplified Chinese translations: the embedded .qm files load, the main window
// shows translated texts, both .ts files are complete (no unfinished message, same messages,
// placeholders and mnemonics kept), the stored language choice is applied. Screenshots of the
// main window in German and Chinese go to the build's tests/ui/screenshots/.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLocale>
#include <QMenu>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTranslator>
#include <QXmlStreamReader>

#include "core/common/Progress.h"
#include "core/synth/StackGenerator.h"
#include "ui/main/Language.h"
#include "ui/main/LaunchOptions.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/main/ThumbnailStrip.h"
#include "ui/register/ParamsDialog.h"
#include "ui/view/SlideView.h"

// The .ts files are read from the source tree (WSI_TRANSLATIONS_SOURCE_DIR, set by tests/ui/CMakeLists.txt;
// not derived from __FILE__, which ccache's base-dir rewriting makes relative).

using namespace wsi;
using namespace wsi::ui;

namespace {

struct TsMessage {
  QString context, source, translation;
  bool unfinished = false;
};

// Every <message> of a Qt Linguist file (obsolete and vanished ones count as unfinished).
QList<TsMessage> readTs(const QString& path, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    *error = path + QStringLiteral(": ") + file.errorString();
    return {};
  }
  QList<TsMessage> out;
  QString context;
  QXmlStreamReader xml(&file);
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    if (xml.name() == QLatin1String("name")) {
      context = xml.readElementText();
    } else if (xml.name() == QLatin1String("message")) {
      TsMessage m{context, {}, {}, false};
      while (xml.readNextStartElement()) {
        if (xml.name() == QLatin1String("source")) {
          m.source = xml.readElementText();
        } else if (xml.name() == QLatin1String("translation")) {
          m.unfinished = !xml.attributes().value(QLatin1String("type")).isEmpty();
          m.translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
        } else {
          xml.skipCurrentElement();
        }
      }
      m.unfinished = m.unfinished || m.translation.isEmpty();
      out.push_back(m);
    }
  }
  if (xml.hasError()) *error = path + QStringLiteral(": ") + xml.errorString();
  return out;
}

QString tsPath(const QString& lang) {
  return QDir::cleanPath(QStringLiteral(WSI_TRANSLATIONS_SOURCE_DIR "/wsistack_") + lang + QStringLiteral(".ts"));
}

QSet<QString> placeholders(const QString& text) {
  QSet<QString> out;
  static const QRegularExpression re(QStringLiteral("%\\d+"));
  for (auto it = re.globalMatch(text); it.hasNext();) out.insert(it.next().captured());
  return out;
}

// "&F" marks a mnemonic; "&&" and "& " (a plain ampersand) do not.
bool hasMnemonic(const QString& text) {
  static const QRegularExpression re(QStringLiteral("&[^&\\s]"));
  return QString(text).remove(QStringLiteral("&&")).contains(re);
}

void removeTranslators() {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) delete t;  // ~QTranslator uninstalls it
}

}  // namespace

class TranslationTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void embeddedQmLoads_data();
  void embeddedQmLoads();
  void mainWindowIsTranslated_data();
  void mainWindowIsTranslated();
  void tsFilesAreComplete();
  void launchErrorsAreTranslated();
  void storedLanguageIsInstalled();
  void languageMenuListsLanguages();
  void screenshots();
  void cleanup() { removeTranslators(); }

 private:
  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-tr-XXXXXX")};
  QString m_stackDir;
};

void TranslationTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QVERIFY(m_tmp.isValid());
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_tmp.filePath(QStringLiteral("settings")));
  QCoreApplication::setOrganizationName(QStringLiteral("WSIStackTest"));
  QCoreApplication::setApplicationName(QStringLiteral("wsistack-translation-test"));
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
}

void TranslationTest::embeddedQmLoads_data() {
  QTest::addColumn<QString>("lang");
  QTest::newRow("de") << QStringLiteral("de");
  QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
}

void TranslationTest::embeddedQmLoads() {
  QFETCH(QString, lang);
  QTranslator translator;
  QVERIFY(translator.load(QStringLiteral(":/i18n/wsistack_") + lang + QStringLiteral(".qm")));
  QVERIFY(!translator.isEmpty());
  QCOMPARE(translator.language(), lang);
}

void TranslationTest::mainWindowIsTranslated_data() {
  QTest::addColumn<QString>("lang");
  QTest::addColumn<QString>("openFolder");
  QTest::addColumn<QString>("fileMenu");
  QTest::newRow("de") << QStringLiteral("de") << QStringLiteral("&Ordner öffnen…") << QStringLiteral("&Datei");
  QTest::newRow("zh_CN") << QStringLiteral("zh_CN") << QStringLiteral("打开文件夹(&F)…") << QStringLiteral("文件(&F)");
}

void TranslationTest::mainWindowIsTranslated() {
  QFETCH(QString, lang);
  QFETCH(QString, openFolder);
  QFETCH(QString, fileMenu);
  auto* translator = new QTranslator(qApp);
  QVERIFY(translator->load(QStringLiteral(":/i18n/wsistack_") + lang + QStringLiteral(".qm")));
  QVERIFY(QCoreApplication::installTranslator(translator));
  MainWindow window;
  QCOMPARE(window.actions()->openFolder->text(), openFolder);
  QCOMPARE(window.actions()->fileMenu->title(), fileMenu);
  QVERIFY(window.actions()->openFolder->text() != QStringLiteral("Open &Folder…"));
}

void TranslationTest::tsFilesAreComplete() {
  QString error;
  const QList<TsMessage> de = readTs(tsPath(QStringLiteral("de")), &error);
  QVERIFY2(error.isEmpty(), qPrintable(error));
  const QList<TsMessage> zh = readTs(tsPath(QStringLiteral("zh_CN")), &error);
  QVERIFY2(error.isEmpty(), qPrintable(error));
  QVERIFY2(de.size() > 100, qPrintable(QString::number(de.size())));  // the GUI has well over 100 strings
  QCOMPARE(zh.size(), de.size());
  for (const QList<TsMessage>* file : {&de, &zh}) {
    for (const TsMessage& m : *file) {
      const QString where = m.context + QStringLiteral(" / ") + m.source;
      QVERIFY2(!m.unfinished, qPrintable(QStringLiteral("unfinished: ") + where));
      QVERIFY2(placeholders(m.translation) == placeholders(m.source),
               qPrintable(QStringLiteral("placeholders differ: ") + where + QStringLiteral(" → ") + m.translation));
      QVERIFY2(hasMnemonic(m.translation) == hasMnemonic(m.source),
               qPrintable(QStringLiteral("mnemonic differs: ") + where + QStringLiteral(" → ") + m.translation));
    }
  }
  for (qsizetype i = 0; i < de.size(); ++i) {  // lupdate writes both files in the same order
    QCOMPARE(zh[i].context, de[i].context);
    QCOMPARE(zh[i].source, de[i].source);
  }
}

void TranslationTest::launchErrorsAreTranslated() {
  auto* translator = new QTranslator(qApp);
  QVERIFY(translator->load(QStringLiteral(":/i18n/wsistack_de.qm")));
  QCoreApplication::installTranslator(translator);
  const LaunchOptions options = parseLaunchArguments({QStringLiteral("--bogus")});
  QCOMPARE(options.error, QStringLiteral("unbekannte Option --bogus"));
}

void TranslationTest::storedLanguageIsInstalled() {
  auto& app = *qobject_cast<QApplication*>(QCoreApplication::instance());
  setLanguageSetting(QStringLiteral("de"));
  QCOMPARE(languageSetting(), QStringLiteral("de"));
  QCOMPARE(installTranslations(app), QStringLiteral("de"));
  QCOMPARE(QCoreApplication::translate("wsi::ui::MainActions", "&Quit"), QStringLiteral("&Beenden"));
  removeTranslators();

  setLanguageSetting(QStringLiteral("zh_CN"));
  QCOMPARE(installTranslations(app), QStringLiteral("zh_CN"));
  QCOMPARE(QCoreApplication::translate("wsi::ui::MainActions", "&Quit"), QStringLiteral("退出(&Q)"));
  removeTranslators();

  setLanguageSetting(QStringLiteral("en"));
  QCOMPARE(installTranslations(app), QStringLiteral("en"));
  QCOMPARE(QCoreApplication::translate("wsi::ui::MainActions", "&Quit"), QStringLiteral("&Quit"));
  // English has its own plural forms: "1 pair", not "1 pairs".
  QCOMPARE(QCoreApplication::translate("wsi::ui::ResultsPanel", "%1: Dice %2 ± %3 (%n pairs)", nullptr, 1),
           QStringLiteral("%1: Dice %2 ± %3 (1 pair)"));
  QCOMPARE(QCoreApplication::translate("wsi::ui::ResultsPanel", "%1: Dice %2 ± %3 (%n pairs)", nullptr, 2),
           QStringLiteral("%1: Dice %2 ± %3 (2 pairs)"));
  removeTranslators();

  // "system" follows the process locale (run with LC_ALL=de_DE.UTF-8 to see German chosen).
  setLanguageSetting(QStringLiteral("system"));
  const QLocale locale = QLocale::system();
  const bool chinese = locale.language() == QLocale::Chinese && locale.territory() == QLocale::China;
  const QString expected = locale.language() == QLocale::German ? QStringLiteral("de")
                           : chinese                            ? QStringLiteral("zh_CN")
                                                                : QStringLiteral("en");
  removeTranslators();
  QCOMPARE(installTranslations(app), expected);
  removeTranslators();

  setLanguageSetting(QStringLiteral("klingon"));  // an unknown stored value means "system"
  QCOMPARE(languageSetting(), QStringLiteral("system"));
  setLanguageSetting(QStringLiteral("system"));
}

void TranslationTest::languageMenuListsLanguages() {
  MainWindow window;
  addLanguageMenu(window);
  QMenu* language = nullptr;
  for (QAction* a : window.actions()->viewMenu->actions()) {
    if (a->menu() && a->text() == QStringLiteral("&Language")) language = a->menu();
  }
  QVERIFY(language);
  QStringList codes, texts;
  for (QAction* a : language->actions()) {
    codes << a->data().toString();
    texts << a->text();
    QCOMPARE(a->isChecked(), a->data().toString() == languageSetting());
  }
  QCOMPARE(codes, availableLanguages());
  QCOMPARE(texts, (QStringList{QStringLiteral("System"), QStringLiteral("English"), QStringLiteral("Deutsch"),
                               QStringLiteral("简体中文")}));
  // Choosing Deutsch stores it and says so in a message box (closed here as soon as it shows).
  bool told = false;
  QTimer::singleShot(0, this, [&told] {
    if (QWidget* box = QApplication::activeModalWidget()) {
      told = true;
      box->close();
    }
  });
  language->actions().at(2)->trigger();
  QVERIFY(told);
  QCOMPARE(languageSetting(), QStringLiteral("de"));
  QVERIFY(language->actions().at(2)->isChecked());
  setLanguageSetting(QStringLiteral("system"));
}

void TranslationTest::screenshots() {
  m_stackDir = m_tmp.filePath(QStringLiteral("tiny"));
  QCOMPARE(generateStack(synthPreset("tiny"), m_stackDir.toStdString(), Progress::none()).sections, 4);
  for (const QString& lang : {QStringLiteral("de"), QStringLiteral("zh_CN")}) {
    auto* translator = new QTranslator(qApp);
    QVERIFY(translator->load(QStringLiteral(":/i18n/wsistack_") + lang + QStringLiteral(".qm")));
    QCoreApplication::installTranslator(translator);
    MainWindow window;
    new RegistrationDocks(window);  // owned by the window
    addLanguageMenu(window);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openPaths({m_stackDir}));
    SlideView* view = window.slideView();
    QTRY_VERIFY_WITH_TIMEOUT(view->slide() && view->pendingTiles() == 0, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(window.thumbnailStrip()->thumbnailsLoaded(), 4, 20000);
    QCoreApplication::processEvents();
    const QString path = QStringLiteral(WSI_SCREENSHOT_DIR "/main_window_") + lang + QStringLiteral(".png");
    QVERIFY2(window.grab().save(path), qPrintable(path));
    window.actions()->viewMenu->popup(window.mapToGlobal(QPoint(60, 20)));
    QVERIFY(QTest::qWaitForWindowExposed(window.actions()->viewMenu));
    const QString menuPath = QStringLiteral(WSI_SCREENSHOT_DIR "/view_menu_") + lang + QStringLiteral(".png");
    QVERIFY2(window.actions()->viewMenu->grab().save(menuPath), qPrintable(menuPath));
    window.actions()->viewMenu->close();
    ParamsDialog params(RegistrationParams{}, &window);
    params.show();
    QVERIFY(QTest::qWaitForWindowExposed(&params));
    QVERIFY(params.windowTitle() != QStringLiteral("Registration parameters"));
    const QString paramsPath = QStringLiteral(WSI_SCREENSHOT_DIR "/params_dialog_") + lang + QStringLiteral(".png");
    QVERIFY2(params.grab().save(paramsPath), qPrintable(paramsPath));
    params.close();
    removeTranslators();
  }
}

QTEST_MAIN(TranslationTest)
#include "TranslationTest.moc"
