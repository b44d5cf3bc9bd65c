// The alignment check's keys wherever the focus is inside it (not only on the canvas): mode keys
// and section keys typed into the combo boxes, a button, a spin box or the flag list act on the
// view, also inside the main window whose own shortcuts bind F and PgUp/PgDn; the ROI chooser shows
// the ROI names as they are ("ROI 1", not "ROI ROI 1"). A screenshot of the dock goes to
// WSI_SCREENSHOT_DIR.
#include <QAbstractItemView>
#include <QComboBox>
#include <QDockWidget>
#include <QListWidget>
#include <QSpinBox>
#include <QToolButton>
#include <QtTest>

#include "tests/ui/AlignmentCheckTestData.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/check/AlignmentCheckDock.h"
#include "ui/check/AlignmentCheckView.h"
#include "ui/check/CheckCanvas.h"
#include "ui/main/MainWindow.h"

using namespace wsi;
using namespace wsi::ui;
using namespace wsi::test;

class AlignmentCheckKeysTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void keysWorkOnEveryChild();
  void keysBeatTheMainWindowShortcuts();
  void roiChooserShowsTheNames();

 private:
  std::unique_ptr<CheckData> m_data;
};

namespace {

QComboBox* comboWith(QWidget& root, const QString& itemText) {
  for (auto* box : root.findChildren<QComboBox*>())
    if (box->findText(itemText, Qt::MatchStartsWith) >= 0) return box;
  return nullptr;
}

// The registration with two ROIs: the first named "ROI 1", the second without a name.
std::shared_ptr<StackRegistration> namedRois(const StackRegistration& base) {
  auto r = std::make_shared<StackRegistration>(base);
  r->rois[0].name = "ROI 1";
  r->rois.push_back(r->rois[0]);
  r->rois[1].name.clear();
  r->finalToRef.push_back(r->finalToRef[0]);
  r->regionalToRef.push_back(r->regionalToRef[0]);
  return r;
}

}  // namespace

void AlignmentCheckKeysTest::initTestCase() { m_data = makeCheckData(); }

void AlignmentCheckKeysTest::keysWorkOnEveryChild() {
  AlignmentCheckView view;
  view.resize(1000, 700);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setRegistration(m_data->registered);
  view.setSection(1);
  QComboBox* modeBox = comboWith(view, QStringLiteral("Blend"));
  QVERIFY(modeBox);
  auto* spin = view.findChild<QSpinBox*>();
  QVERIFY(spin);
  QToolButton* button = nullptr;
  for (auto* b : view.findChildren<QToolButton*>())
    if (b->text() == QStringLiteral("Fit")) button = b;
  QVERIFY(button);
  const struct {
    QWidget* target;
    Qt::Key key;
    CheckMode mode;
  } modeKeys[] = {{modeBox, Qt::Key_C, CheckMode::Checkerboard},
                  {spin, Qt::Key_D, CheckMode::Difference},
                  {button, Qt::Key_B, CheckMode::Blend},
                  {view.flagList(), Qt::Key_S, CheckMode::SideBySide},
                  {modeBox, Qt::Key_F, CheckMode::Flicker}};
  for (const auto& k : modeKeys) {
    k.target->setFocus();
    QTest::keyClick(k.target, k.key);
    QCOMPARE(view.mode(), k.mode);
    QCOMPARE(modeBox->currentData().toInt(), int(k.mode));  // the combo follows, not its own key search
  }
  const int spinValue = spin->value();
  spin->setFocus();
  QTest::keyClick(spin, Qt::Key_PageDown);
  QCOMPARE(view.section(), 2);
  QCOMPARE(spin->value(), spinValue);  // the spin box did not page
  QTest::keyClick(view.flagList(), Qt::Key_BracketLeft);
  QCOMPARE(view.section(), 1);
  QTest::keyClick(view.canvas(), Qt::Key_PageDown);  // the canvas itself still works
  QCOMPARE(view.section(), 2);
  QTest::keyClick(spin, Qt::Key_Up);  // keys the view does not use stay with the child
  QCOMPARE(spin->value(), spinValue + 1);
}

void AlignmentCheckKeysTest::keysBeatTheMainWindowShortcuts() {
  MainWindow window;
  auto* check = new AlignmentCheckDock(window);
  window.resize(1400, 900);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();
  QVERIFY(sessiontest::attachResult(window, m_data->registered));
  AlignmentCheckView* view = check->view();
  QTRY_COMPARE(view->sections(), 4);
  view->setSection(1);
  QComboBox* modeBox = comboWith(*view, QStringLiteral("Blend"));
  QVERIFY(modeBox);
  modeBox->setFocus();
  // F is also the main window's "Fit", PgDn its "Next slice": inside the dock they are the dock's.
  QTest::keyClick(modeBox, Qt::Key_F);
  QCOMPARE(view->mode(), CheckMode::Flicker);
  QTest::keyClick(modeBox, Qt::Key_PageDown);
  QCOMPARE(view->section(), 2);
  QTest::keyClick(view->flagList(), Qt::Key_PageUp);
  QCOMPARE(view->section(), 1);
  view->setMode(CheckMode::SideBySide);
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  QTRY_VERIFY_WITH_TIMEOUT(view->settled(), 30000);
  check->dock()->grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/alignment-check-dock-keys.png"));
}

void AlignmentCheckKeysTest::roiChooserShowsTheNames() {
  AlignmentCheckView view;
  view.resize(1000, 700);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setRegistration(namedRois(*m_data->registered));
  QComboBox* roiBox = comboWith(view, QStringLiteral("Whole stack"));
  QVERIFY(roiBox);
  QCOMPARE(roiBox->count(), 4);
  QCOMPARE(roiBox->itemText(0), QStringLiteral("ROI 1"));  // as it is named, not "ROI ROI 1"
  QCOMPARE(roiBox->itemText(1), QStringLiteral("ROI 2"));  // an unnamed ROI is numbered
  QVERIFY(roiBox->itemText(2).startsWith(QStringLiteral("Whole stack, merged field")));
  QVERIFY(roiBox->itemText(3).startsWith(QStringLiteral("Whole stack, whole-tissue")));
  QTRY_VERIFY_WITH_TIMEOUT(view.settled(), 30000);
  saveScreenshot(view, QStringLiteral("alignment-check-roi-names.png"));
  roiBox->showPopup();
  QTest::qWait(50);
  roiBox->view()->window()->grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/alignment-check-roi-chooser.png"));
  roiBox->hidePopup();
}

QTEST_MAIN(AlignmentCheckKeysTest)
#include "AlignmentCheckKeysTest.moc"
