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
 private slots:
  void germanHasTwoForms();
  void chineseHasOneForm();
  void exportRolesAreTranslatedApart();
  void projectMismatchHasTwoCounts();
};

namespace {

QString translated(const char* context, const char* source, int n, const char* comment = nullptr) {
  return QCoreApplication::translate(context, source, comment, n);
}

}  // namespace

void PluralFormsTest::germanHasTwoForms() {
  QTranslator translator;
  QVERIFY(translator.load(QStringLiteral(":/i18n/wsistack_de.qm")));
  QCoreApplication::installTranslator(&translator);
  const char* pairs = "%1: Dice %2 ± %3 (%n pairs)";
  QCOMPARE(translated("wsi::ui::ResultsPanel", pairs, 1).arg(QStringLiteral("v1")).arg(0.9).arg(0.1),
           QStringLiteral("v1: Dice 0.9 ± 0.1 (1 Paar)"));
  QCOMPARE(translated("wsi::ui::ResultsPanel", pairs, 3).arg(QStringLiteral("v1")).arg(0.9).arg(0.1),
           QStringLiteral("v1: Dice 0.9 ± 0.1 (3 Paare)"));
  const char* slices = "%n slices registered onto slice %1 in %2 s";
  QCOMPARE(translated("wsi::ui::ResultsPanel", slices, 1).arg(1).arg(2), QStringLiteral("1 Schnitt in 2 s auf Schnitt 1 registriert"));
  QCOMPARE(translated("wsi::ui::ResultsPanel", slices, 4).arg(2).arg(3), QStringLiteral("4 Schnitte in 3 s auf Schnitt 2 registriert"));
  const char* triangles = "%1: volume %2 µm³, length %3 µm, %n triangles";
  QVERIFY(translated("wsi::ui::VesselDock", triangles, 1).endsWith(QStringLiteral(" 1 Dreieck")));
  QVERIFY(translated("wsi::ui::VesselDock", triangles, 5000).endsWith(QStringLiteral(" 5000 Dreiecke")));
  QCOMPARE(translated("wsi::ui::CoreJob", "unknown error", -1), QStringLiteral("unbekannter Fehler"));
  QCoreApplication::removeTranslator(&translator);
}

void PluralFormsTest::chineseHasOneForm() {
  QTranslator translator;
  QVERIFY(translator.load(QStringLiteral(":/i18n/wsistack_zh_CN.qm")));
  QCoreApplication::installTranslator(&translator);
  const char* pairs = "%1: Dice %2 ± %3 (%n pairs)";
  QCOMPARE(translated("wsi::ui::ResultsPanel", pairs, 1).arg(QStringLiteral("v1")).arg(0.9).arg(0.1),
           QStringLiteral("v1：Dice 0.9 ± 0.1（1 对）"));
  QCOMPARE(translated("wsi::ui::ResultsPanel", pairs, 3).arg(QStringLiteral("v1")).arg(0.9).arg(0.1),
           QStringLiteral("v1：Dice 0.9 ± 0.1（3 对）"));
  QCoreApplication::removeTranslator(&translator);
}

void PluralFormsTest::exportRolesAreTranslatedApart() {
  QTranslator translator;
  QVERIFY(translator.load(QStringLiteral(":/i18n/wsistack_de.qm")));
  QCoreApplication::installTranslator(&translator);
  const QString title = translated("wsi::ui::ExportDialog", "Export", -1, "window title");
  const QString label = translated("wsi::ui::ExportDialog", "Export", -1, "form label: what to export");
  const QString button = translated("wsi::ui::ExportDialog", "Export", -1, "button: start the export");
  QCOMPARE(title, QStringLiteral("Exportieren"));
  QCOMPARE(button, QStringLiteral("Exportieren"));
  QVERIFY2(label != button && label != QStringLiteral("Export"), qPrintable(label));
  QCoreApplication::removeTranslator(&translator);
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
  QTranslator translator;
  QVERIFY(translator.load(QStringLiteral(":/i18n/wsistack_de.qm")));
  QCoreApplication::installTranslator(&translator);
  QVERIFY(!wsi::ui::registrationForStack(project, &why));
  QCOMPARE(why, QStringLiteral("das gespeicherte Ergebnis gilt für 3 Schnitte, das Projekt hat 1 aktiven Schnitt"));
  QCoreApplication::removeTranslator(&translator);
}

QTEST_GUILESS_MAIN(PluralFormsTest)
#include "PluralFormsTest.moc"
