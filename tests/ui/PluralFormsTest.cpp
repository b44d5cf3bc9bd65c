// The count strings use Qt's %n plural form and the Export dialog's "Export"s are told apart by
// their disambiguation comments: the embedded German and Chinese translations give the singular
// and plural German forms, the one Chinese form, and a different German text for the form label.
// The project's "result is for n slices, the project has m" message (two counts) in English and German.
#include <QCoreApplication>
#include <QTranslator>
#include <QtTest>

#include "core/project/Project.h"
#include "ui/project/ProjectState.h"

class PluralFormsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void germanHasTwoForms();
  void chineseHasOneForm();
  void exportRolesAreTranslatedApart();
  void projectMismatchHasTwoCounts();
};

namespace {

QString translated(const char* context, const char* source, int n, const char* comment = nullptr) {
  return QCoreApplication::translate(context, source, comment, n);
}

QString dice(int pairs) {
  return translated("wsi::ui::ResultsPanel", "%1: Dice %2 ± %3 (%n pairs)", pairs)
      .arg(QStringLiteral("v1"))
      .arg(0.9)
      .arg(0.1);
}

// The embedded translation of `lang` (de, zh_CN) is installed while this lives.
class Installed {
 public:
  explicit Installed(const QString& lang) {
    m_ok = m_translator.load(QStringLiteral(":/i18n/wsistack_") + lang + QStringLiteral(".qm")) &&
           QCoreApplication::installTranslator(&m_translator);
  }
  ~Installed() { QCoreApplication::removeTranslator(&m_translator); }
  bool ok() const { return m_ok; }

 private:
  QTranslator m_translator;
  bool m_ok = false;
};

}  // namespace

void PluralFormsTest::germanHasTwoForms() {
  const Installed de(QStringLiteral("de"));
  QVERIFY(de.ok());
  QCOMPARE(dice(1), QStringLiteral("v1: Dice 0.9 ± 0.1 (1 Paar)"));
  QCOMPARE(dice(3), QStringLiteral("v1: Dice 0.9 ± 0.1 (3 Paare)"));
  const char* slices = "%n slices registered onto slice %1 in %2 s";
  QCOMPARE(translated("wsi::ui::ResultsPanel", slices, 1).arg(1).arg(2),
           QStringLiteral("1 Schnitt in 2 s auf Schnitt 1 registriert"));
  QCOMPARE(translated("wsi::ui::ResultsPanel", slices, 4).arg(2).arg(3),
           QStringLiteral("4 Schnitte in 3 s auf Schnitt 2 registriert"));
  const char* triangles = "%1: volume %2, length %3, %n triangles";
  QVERIFY(translated("wsi::ui::VesselDock", triangles, 1).endsWith(QStringLiteral(" 1 Dreieck")));
  QVERIFY(translated("wsi::ui::VesselDock", triangles, 5000).endsWith(QStringLiteral(" 5000 Dreiecke")));
  QCOMPARE(translated("wsi::ui::CoreJob", "unknown error", -1), QStringLiteral("unbekannter Fehler"));
}

void PluralFormsTest::chineseHasOneForm() {
  const Installed zh(QStringLiteral("zh_CN"));
  QVERIFY(zh.ok());
  QCOMPARE(dice(1), QStringLiteral("v1：Dice 0.9 ± 0.1（1 对）"));
  QCOMPARE(dice(3), QStringLiteral("v1：Dice 0.9 ± 0.1（3 对）"));
}

void PluralFormsTest::exportRolesAreTranslatedApart() {
  const Installed de(QStringLiteral("de"));
  QVERIFY(de.ok());
  const QString title = translated("wsi::ui::ExportDialog", "Export", -1, "window title");
  const QString label = translated("wsi::ui::ExportDialog", "Export", -1, "form label: what to export");
  const QString button = translated("wsi::ui::ExportDialog", "Export", -1, "button: start the export");
  QCOMPARE(title, QStringLiteral("Exportieren"));
  QCOMPARE(button, QStringLiteral("Exportieren"));
  QVERIFY2(label != button && label != QStringLiteral("Export"), qPrintable(label));
}

void PluralFormsTest::projectMismatchHasTwoCounts() {
  wsi::Project project;
  project.slices = {{"/data/a.tif", false}, {"/data/b.tif", true}};  // one active slice
  auto reg = std::make_shared<wsi::StackRegistration>();
  reg->files = {"/data/a.tif", "/data/b.tif", "/data/c.tif"};
  project.result = wsi::ProjectResult{};
  project.result->registration = reg;
  QString why;
  QVERIFY(!wsi::ui::registrationForStack(project, &why));
  QCOMPARE(why, QStringLiteral("the saved result is for 3 slices, the project has 1 active slices"));
  const Installed de(QStringLiteral("de"));
  QVERIFY(de.ok());
  QVERIFY(!wsi::ui::registrationForStack(project, &why));
  QCOMPARE(why, QStringLiteral("das gespeicherte Ergebnis gilt für 3 Schnitte, das Projekt hat 1 aktiven Schnitt"));
}

QTEST_GUILESS_MAIN(PluralFormsTest)
#include "PluralFormsTest.moc"
