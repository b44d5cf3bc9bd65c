// The generated parameters dialog: defaults round trip, editors of the right kind per JSON type,
// choices from validate(), refusal of a bad value with the message shown, defaults button.
#include <filesystem>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QWheelEvent>
#include <QtTest>

#include "ui/register/JsonForm.h"
#include "ui/register/ParamLabels.h"
#include "ui/register/ParamsDialog.h"

using namespace wsi;
using namespace wsi::ui;

class ParamsDialogTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void defaultsRoundTrip();
  void editorsFollowTheJsonTypes();
  void changedValuesComeBack();
  void badValueIsRefusedWithTheMessage();
  void defaultsButtonRestores();
  void everyLabelIsTranslatable();
};

namespace {
void keys(const Json& j, std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    out.push_back(it.key());
    if (it->is_object()) keys(*it, out);
  }
}
}  // namespace

void ParamsDialogTest::everyLabelIsTranslatable() {
  std::vector<std::string> all;
  keys(Json(RegistrationParams{}), all);
  QVERIFY(all.size() > 40);
  for (const auto& k : all) {
    const QString label = labelFromKey(k);
    bool listed = false;
    for (const char* l : paramLabels()) listed = listed || label == QLatin1String(l);
    QVERIFY2(listed, qPrintable(QStringLiteral("add \"%1\" to ui/register/ParamLabels.cpp").arg(label)));
  }
  QCOMPARE(labelFromKey("siftOctaveLayers"), QStringLiteral("Sift octave layers"));
}

void ParamsDialogTest::defaultsRoundTrip() {
  ParamsDialog dialog(RegistrationParams{});
  QCOMPARE(dialog.form()->value(), Json(RegistrationParams{}));
  dialog.accept();
  QVERIFY2(dialog.result() == int(QDialog::Accepted), qPrintable(dialog.problemsText()));
  QCOMPARE(Json(dialog.params()), Json(RegistrationParams{}));
}

void ParamsDialogTest::editorsFollowTheJsonTypes() {
  ParamsDialog dialog(RegistrationParams{});
  QVERIFY(qobject_cast<QSpinBox*>(dialog.form()->editor("regional.levels")));
  QVERIFY(qobject_cast<QDoubleSpinBox*>(dialog.form()->editor("regional.ratioTest")));
  QVERIFY(qobject_cast<QCheckBox*>(dialog.form()->editor("fine.enabled")));
  QVERIFY(qobject_cast<QSpinBox*>(dialog.form()->editor("wholeTissue.search.coarseMaxSide")));
  // String parameters whose validate() lists the allowed values become combo boxes.
  auto* fit = qobject_cast<QComboBox*>(dialog.form()->editor("regional.fit"));
  QVERIFY(fit);
  QVERIFY(fit->findText(QStringLiteral("rigid")) >= 0);
  QVERIFY(fit->findText(QStringLiteral("similarity")) >= 0);
  QVERIFY(ParamsDialog::stringChoices().count("regional.cost") == 1);
  QVERIFY(dialog.form()->editor("no.such") == nullptr);
  QVERIFY(dialog.form()->editor("reference") == nullptr);  // chosen in the main window, passed through
  // The wheel over an unfocused spin box scrolls the form instead of changing the value.
  auto* levels = qobject_cast<QSpinBox*>(dialog.form()->editor("regional.levels"));
  const int before = levels->value();
  QWheelEvent wheel(QPointF(5, 5), levels->mapToGlobal(QPointF(5, 5)), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(levels, &wheel);
  QCOMPARE(levels->value(), before);
}

void ParamsDialogTest::changedValuesComeBack() {
  RegistrationParams start;
  start.reference = 2;
  start.regional.maxMatches = 12;
  ParamsDialog dialog(start);
  QCOMPARE(qobject_cast<QSpinBox*>(dialog.form()->editor("regional.maxMatches"))->value(), 12);
  qobject_cast<QSpinBox*>(dialog.form()->editor("regional.levels"))->setValue(3);
  qobject_cast<QDoubleSpinBox*>(dialog.form()->editor("regional.ratioTest"))->setValue(0.65);
  qobject_cast<QCheckBox*>(dialog.form()->editor("fine.enabled"))->setChecked(true);
  qobject_cast<QComboBox*>(dialog.form()->editor("regional.fit"))->setCurrentText(QStringLiteral("similarity"));
  dialog.accept();
  QCOMPARE(dialog.result(), int(QDialog::Accepted));
  QCOMPARE(dialog.params().reference, 2);
  QCOMPARE(dialog.params().regional.levels, 3);
  QCOMPARE(dialog.params().regional.ratioTest, 0.65);
  QCOMPARE(dialog.params().regional.maxMatches, 12);
  QVERIFY(dialog.params().fine.enabled);
  QVERIFY(dialog.params().regional.fit == wsi::FitModel::Similarity);
}

void ParamsDialogTest::badValueIsRefusedWithTheMessage() {
  RegistrationParams start;
  start.regional.levels = 3;
  ParamsDialog dialog(start);
  dialog.resize(560, 760);
  dialog.show();
  QVERIFY(QTest::qWaitForWindowExposed(&dialog));
  auto* levels = qobject_cast<QSpinBox*>(dialog.form()->editor("regional.levels"));
  levels->setValue(0);
  qobject_cast<QDoubleSpinBox*>(dialog.form()->editor("regional.ratioTest"))->setValue(1.5);
  dialog.accept();
  QVERIFY(dialog.isVisible());
  QCOMPARE(dialog.result(), int(QDialog::Rejected));
  QCOMPARE(dialog.params().regional.levels, 3);  // the accepted params did not change
  const QString text = dialog.problemsText();
  QVERIFY2(text.contains(QStringLiteral("regional.levels: must be")), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("regional.ratioTest")), qPrintable(text));
  QVERIFY(!levels->styleSheet().isEmpty());  // marked
  QVERIFY(dialog.form()->editor("regional.maxMatches")->styleSheet().isEmpty());
  // Show the problem in the screenshot: scroll the bad editor into view.
  if (auto* area = dialog.findChild<QScrollArea*>()) area->ensureWidgetVisible(levels);
  QTest::qWait(50);
  std::filesystem::create_directories(WSI_SCREENSHOT_DIR);
  QVERIFY(dialog.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/params-dialog-invalid.png")));
  // Fixing the values lets OK through.
  levels->setValue(2);
  qobject_cast<QDoubleSpinBox*>(dialog.form()->editor("regional.ratioTest"))->setValue(0.8);
  dialog.accept();
  QCOMPARE(dialog.result(), int(QDialog::Accepted));
  QCOMPARE(dialog.params().regional.levels, 2);
  QVERIFY(dialog.problemsText().isEmpty());
}

void ParamsDialogTest::defaultsButtonRestores() {
  RegistrationParams start;
  start.reference = 1;
  start.regional.levels = 2;
  start.fine.enabled = true;
  ParamsDialog dialog(start);
  dialog.restoreDefaults();
  RegistrationParams expected;
  expected.reference = 1;  // the stack's reference is kept
  QCOMPARE(dialog.form()->value(), Json(expected));
  dialog.resize(560, 760);
  dialog.show();
  QVERIFY(QTest::qWaitForWindowExposed(&dialog));
  QVERIFY(dialog.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/params-dialog.png")));
  // The end of the form: the fine stage and the stack-level solution.
  auto* scroll = dialog.findChild<QScrollArea*>();
  QVERIFY(scroll);
  scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
  QVERIFY(dialog.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/params-dialog-end.png")));
}

QTEST_MAIN(ParamsDialogTest)
#include "ParamsDialogTest.moc"
