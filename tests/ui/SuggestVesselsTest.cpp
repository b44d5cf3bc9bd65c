// Edit ▸ Suggest Vessels on a generated stack: the boxes drawn are core's suggestions for the
// reference slide, clicking ✓ makes one an ROI with exactly that box (undoable), ✕ dismisses one,
// Cancel ends a run without suggestions, opening another stack drops them, and the settings dialog's
// values are what the next run uses.
#include <QAction>
#include <QCheckBox>
#include <QDir>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"
#include "core/synth/StackGenerator.h"
#include "core/vessel/VesselSuggest.h"
#include "ui/main/MainWindow.h"
#include "ui/roi/RoiModel.h"
#include "ui/suggest/SuggestSettingsDialog.h"
#include "ui/suggest/SuggestionOverlay.h"
#include "ui/suggest/VesselSuggestActions.h"
#include "ui/view/SlideView.h"

using namespace wsi;
using namespace wsi::ui;

class SuggestVesselsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_tmp.isValid());
    m_stackDir = m_tmp.filePath(QStringLiteral("tiny"));
    generateStack(synthPreset("tiny"), m_stackDir.toStdString(), Progress::none());
  }

  void suggestsAcceptsDismisses() {
    MainWindow window;
    auto* suggest = new VesselSuggestActions(window);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(!suggest->suggestAction()->isEnabled());  // no stack yet
    QVERIFY(window.openPaths({m_stackDir}));
    QVERIFY(suggest->suggestAction()->isEnabled());
    QCOMPARE(suggest->suggestAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V));
    window.setCurrentSlice(1);  // the suggestion shows the reference first

    QSignalSpy finished(suggest, &VesselSuggestActions::finished);
    suggest->suggestAction()->trigger();
    QVERIFY(suggest->isRunning());
    QVERIFY(suggest->cancelButton()->isVisible());
    QVERIFY(finished.wait(60000));
    QCOMPARE(window.currentSlice(), window.referenceSlice());

    // What is drawn is core's suggestion for the reference slide.
    const std::string ref = window.stack()->slice(size_t(window.referenceSlice())).path();
    const SuggestResult core = suggestVessels(*openSlide(ref), SuggestParams{}, Progress::none());
    const auto& shown = suggest->overlay()->suggestions();
    QVERIFY2(shown.size() >= 2, qPrintable(suggest->statusText()));
    QCOMPARE(shown.size(), core.suggestions.size());
    for (size_t i = 0; i < shown.size(); ++i) {
      QCOMPARE(shown[i].box0, core.suggestions[i].box0);
      QCOMPARE(shown[i].score, core.suggestions[i].score);
    }
    QVERIFY(suggest->overlay()->isShown());
    QVERIFY(suggest->dismissAction()->isEnabled());
    QVERIFY2(suggest->statusText().contains(QStringLiteral("suggested")), qPrintable(suggest->statusText()));
    QTest::qWait(300);  // tiles
    QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
    window.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/suggest-vessels.png"));

    // ✓ on the first: an ROI with exactly its box; the suggestion leaves the view.
    SlideView* view = window.slideView();
    const cv::Rect box = shown[0].box0;
    const size_t before = shown.size();
    const int rois = window.roiModel()->count();
    QTest::mouseClick(view, Qt::LeftButton, {}, suggest->overlay()->acceptButton(0, *view).center().toPoint());
    QCOMPARE(window.roiModel()->count(), rois + 1);
    QCOMPARE(window.roiModel()->item(rois).box0, QRect(box.x, box.y, box.width, box.height));
    QCOMPARE(suggest->overlay()->suggestions().size(), before - 1);
    window.roiModel()->undo();  // an ordinary ROI edit
    QCOMPARE(window.roiModel()->count(), rois);

    // ✕ on the (new) first: gone, no ROI.
    QTest::mouseClick(view, Qt::LeftButton, {}, suggest->overlay()->dismissButton(0, *view).center().toPoint());
    QCOMPARE(suggest->overlay()->suggestions().size(), before - 2);
    QCOMPARE(window.roiModel()->count(), rois);

    // Another slice: the boxes (reference coordinates) are not drawn there.
    window.setCurrentSlice(1);
    QVERIFY(!suggest->overlay()->isShown());
    window.setCurrentSlice(window.referenceSlice());
    QVERIFY(suggest->overlay()->isShown());

    suggest->dismissAction()->trigger();
    QVERIFY(suggest->overlay()->suggestions().empty());
    QVERIFY(!suggest->dismissAction()->isEnabled());
  }

  // Edit ▸ Suggestion Settings…: what the dialog sets is what the next run uses, and it is remembered;
  // malformed stored settings give the defaults.
  void settingsAreUsedAndRemembered() {
    QSettings().remove(QStringLiteral("suggest/params"));
    SuggestSettingsDialog dialog(SuggestSettingsDialog::load());
    QCOMPARE(dialog.params().maxCount, SuggestParams{}.maxCount);
    auto* max = dialog.findChild<QSpinBox*>();
    auto* filled = dialog.findChild<QCheckBox*>();
    QVERIFY(max && filled && filled->isChecked());
    max->setValue(1);
    filled->setChecked(false);
    QCOMPARE(dialog.params().enclosedLevels, 0);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
    dialog.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/suggest-settings.png"));
    filled->setChecked(true);
    SuggestSettingsDialog::store(dialog.params());
    QCOMPARE(SuggestSettingsDialog::load().maxCount, 1);

    MainWindow window;
    auto* suggest = new VesselSuggestActions(window);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openPaths({m_stackDir}));
    QVERIFY(suggest->settingsAction()->isEnabled());
    QSignalSpy finished(suggest, &VesselSuggestActions::finished);
    suggest->suggest();
    QVERIFY(finished.wait(60000));
    SuggestParams one;
    one.maxCount = 1;
    const std::string ref = window.stack()->slice(size_t(window.referenceSlice())).path();
    const SuggestResult core = suggestVessels(*openSlide(ref), one, Progress::none());
    QCOMPARE(suggest->overlay()->suggestions().size(), size_t(1));
    QCOMPARE(suggest->overlay()->suggestions()[0].box0, core.suggestions.at(0).box0);

    dialog.restoreDefaults();
    QCOMPARE(dialog.params().maxCount, SuggestParams{}.maxCount);
    QSettings().setValue(QStringLiteral("suggest/params"), QStringLiteral("{\"maxCount\": \"many\""));
    QCOMPARE(SuggestSettingsDialog::load().maxCount, SuggestParams{}.maxCount);
    QSettings().setValue(QStringLiteral("suggest/params"), QStringLiteral("{\"maxCount\": 0}"));  // invalid
    QCOMPARE(SuggestSettingsDialog::load().maxCount, SuggestParams{}.maxCount);
    QSettings().remove(QStringLiteral("suggest/params"));
  }

  // The work itself stops at its first check of a cancelled token (Cancel does not merely drop a result).
  void cancelledWorkStops() {
    CancelToken token;
    token.cancel();
    Progress progress(nullptr, &token);
    const SlidePtr slide = openSlide((m_stackDir + QStringLiteral("/section-01.tif")).toStdString());
    QVERIFY_THROWS_EXCEPTION(Cancelled, suggestVessels(*slide, SuggestParams{}, progress));
  }

  void cancelStops() {
    MainWindow window;
    auto* suggest = new VesselSuggestActions(window);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openPaths({m_stackDir}));
    QSignalSpy finished(suggest, &VesselSuggestActions::finished);
    suggest->suggest();
    QVERIFY(suggest->isRunning());
    suggest->cancelButton()->click();
    QVERIFY(finished.wait(60000));
    QVERIFY(!suggest->isRunning());
    QVERIFY(suggest->overlay()->suggestions().empty());
    QVERIFY2(suggest->statusText().contains(QStringLiteral("cancelled")), qPrintable(suggest->statusText()));
    QVERIFY(!suggest->cancelButton()->isVisible());
    // It runs again; then another stack drops the suggestions.
    suggest->suggest();
    QVERIFY(finished.wait(60000));
    QVERIFY(!suggest->overlay()->suggestions().empty());
    QVERIFY(window.openPaths({m_stackDir}));
    QVERIFY(suggest->overlay()->suggestions().empty());
  }

 private:
  QTemporaryDir m_tmp;
  QString m_stackDir;
};

QTEST_MAIN(SuggestVesselsTest)
#include "SuggestVesselsTest.moc"
