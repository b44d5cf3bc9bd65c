// The results panel on a hand-made registration: one table row per pair and ROI with statuses and
// flags, one chart series per ROI with the given Dice, mean ± std, time taken.
#include <cmath>
#include <filesystem>

#include <QChart>
#include <QLineSeries>
#include <QTableWidget>
#include <QtTest>

#include "ui/results/ResultsPanel.h"
#include "ui/roi/RoiModel.h"
#include "ui/session/DiceSeries.h"

using namespace wsi;
using namespace wsi::ui;

namespace {

std::shared_ptr<const StackRegistration> fakeRegistration(int slices, int rois) {
  auto reg = std::make_shared<StackRegistration>();
  reg->reference = 1;
  for (int i = 0; i < slices; ++i) reg->files.push_back("/data/s" + std::to_string(i) + ".tif");
  for (int r = 0; r < rois; ++r) reg->rois.push_back({"vessel " + std::to_string(r + 1), cv::Rect(10, 10, 50, 50)});
  reg->seconds = 12.34;
  std::vector<int> order;  // processing order as in core: up from the reference, then down
  for (int m = reg->reference + 1; m < slices; ++m) order.push_back(m);
  for (int m = reg->reference - 1; m >= 0; --m) order.push_back(m);
  for (int m : order) {
    PairReport p;
    p.moving = m;
    p.fixed = m < reg->reference ? m + 1 : m - 1;
    p.whole.angleDeg = 10.0 * m;
    for (int r = 0; r < rois; ++r) {
      RegionalResult rr;
      for (int l = 0; l < 3; ++l) {
        LevelResult lv;
        lv.level = 2 - l;
        lv.matches = 8;
        lv.proposals = 56;
        lv.chosen = 3;
        lv.agreement = 0.5 + 0.2 * l;
        rr.levels.push_back(lv);
      }
      p.regional.push_back(rr);
      p.fine.push_back(FineResult{});
    }
    reg->pairs.push_back(p);
  }
  // Pair 0: too few matches at the finest level of ROI 0 → few matches + fallback.
  PairReport& first = reg->pairs.back();  // slice 0 onto slice 1, processed last
  auto& level = first.regional[0].levels[2];
  level.matches = 1;
  level.proposals = 0;
  level.chosen = -1;
  level.status = StageStatus::Fallback;
  level.issue = LevelIssue::FewMatches;
  first.regional[0].status = StageStatus::Fallback;
  first.status = StageStatus::Fallback;
  // Slice 3 onto 2 (ROI 0) is left 6.2 px from the stack-level solution over its skip pair onto 1.
  for (PairReport& p : reg->pairs) {
    if (p.moving != 3) continue;
    p.stack.assign(size_t(rois), StackCheck{});
    p.stack[0] = {1, StageStatus::Ok, Transform::Identity(), 0.1, 6.2, 1.0};
    LevelResult note;
    note.level = -1;
    note.status = StageStatus::Fallback;
    note.issue = LevelIssue::Inconsistent;
    note.message = "disagrees with the skip pairs by 6.2 px";
    p.regional[0].levels.push_back(note);
    p.regional[0].status = p.status = StageStatus::Fallback;  // as core's solveStack flags it
  }
  // Slice 5 onto 4: vessel 2's box is still 5.3 px apart after registration (misaligned), vessel
  // 1's is aligned but two of its blocks are 9 px apart (deformed).
  for (PairReport& p : reg->pairs) {
    if (p.moving != 4 || rois < 2) continue;
    LevelResult note;
    note.level = -1;
    note.status = StageStatus::Fallback;
    note.issue = LevelIssue::Misaligned;
    note.message = "the tissue in the box is still 5.3 px apart after registration (median of 6 blocks)";
    p.regional[1].levels.push_back(note);
    p.regional[1].misfit.medianPx = 5.3, p.regional[1].misfit.maxPx = 7.0, p.regional[1].misfit.blocks = 6;
    note.issue = LevelIssue::Deformed;
    note.message = "the tissue inside the box is deformed: two of its blocks are still 9.0 px or more apart";
    p.regional[0].levels.push_back(note);
    p.regional[0].misfit.medianPx = 0.8, p.regional[0].misfit.maxPx = 9.5, p.regional[0].misfit.blocks = 1;
    p.regional[0].status = p.regional[1].status = p.status = StageStatus::Fallback;  // as core flags them
  }
  // Slice 2 onto 1: vessel 2's rigid result does not follow the tissue (the tissue check).
  for (PairReport& p : reg->pairs) {
    if (p.moving != 2 || rois < 2) continue;
    LevelResult note;
    note.level = -1;
    note.status = StageStatus::Fallback;
    note.issue = LevelIssue::TissueMoves;
    note.message = "an affine fit moves the tissue around the vessel 6.4 px from the rigid result";
    p.regional[1].levels.push_back(note);
    p.regional[1].status = p.status = StageStatus::Fallback;
    p.tissue.assign(size_t(rois), TissueCheck{});
    p.tissue[1].status = StageStatus::Ok;
    p.tissue[1].shiftPx = 6.4;
    p.tissue[1].flagged = true;
  }
  return reg;
}

}  // namespace

class ResultsPanelTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void rowsSeriesAndStats();
  void noDiceStillShowsTheTable();
  void flagsDiceDrops();
};

void ResultsPanelTest::rowsSeriesAndStats() {
  const auto reg = fakeRegistration(5, 2);
  const std::vector<std::vector<double>> dice = {{0.9, 0.8, 0.85, 0.95}, {0.7, std::nan(""), 0.75, 0.8}};
  ResultsPanel panel;
  panel.setResult(reg, dice);
  QCOMPARE(panel.table()->rowCount(), 4 * 2);
  QCOMPARE(panel.table()->item(0, ResultsPanel::Pair)->text(), QStringLiteral("1 → 2"));
  QCOMPARE(panel.table()->item(0, ResultsPanel::Roi)->text(), QStringLiteral("vessel 1"));
  // Agreement instead of the match count (always the cap); "kept" where the level kept its input.
  QCOMPARE(panel.table()->item(0, ResultsPanel::Agreement)->text(), QStringLiteral("50 % | 70 % | kept"));
  QVERIFY(panel.table()->item(0, ResultsPanel::Agreement)->toolTip().contains(QStringLiteral("1 matches")));
  QCOMPARE(panel.table()->item(0, ResultsPanel::Flags)->text(), QStringLiteral("few matches"));
  QCOMPARE(panel.table()->item(0, ResultsPanel::Dice)->text(), QStringLiteral("0.900"));
  QCOMPARE(panel.table()->item(0, ResultsPanel::Regional)->text(), QStringLiteral("fallback"));
  QCOMPARE(panel.table()->item(1, ResultsPanel::Regional)->text(), QStringLiteral("ok"));
  QCOMPARE(panel.table()->item(1, ResultsPanel::Status)->text(), QStringLiteral("fallback"));  // the pair's worst
  QCOMPARE(panel.table()->item(1, ResultsPanel::Flags)->text(), QString());               // but vessel 2 itself is fine
  QCOMPARE(panel.table()->item(7, ResultsPanel::Pair)->text(), QStringLiteral("5 → 4"));  // rows in stack order
  QCOMPARE(panel.table()->item(2, ResultsPanel::Flags)->text(), QString());
  QCOMPARE(panel.table()->item(2, ResultsPanel::Angle)->text(), QStringLiteral("20.0"));
  // The stack-level residual: shown where the pair had one, with its skip pair in the tool tip.
  QCOMPARE(panel.table()->item(2, ResultsPanel::Residual)->text(), QString());
  QCOMPARE(panel.table()->item(4, ResultsPanel::Pair)->text(), QStringLiteral("4 → 3"));
  QCOMPARE(panel.table()->item(4, ResultsPanel::Residual)->text(), QStringLiteral("6.2"));
  QCOMPARE(panel.table()->item(4, ResultsPanel::Agreement)->text(),
           QStringLiteral("50 % | 70 % | 90 %"));  // the note is no level
  QVERIFY(panel.table()->item(4, ResultsPanel::Residual)->toolTip().contains(QStringLiteral("slice 2")));
  QVERIFY2(panel.table()->item(4, ResultsPanel::Flags)->text().contains(QStringLiteral("inconsistent")),
           qPrintable(panel.table()->item(4, ResultsPanel::Flags)->text()));
  QVERIFY(panel.table()->item(4, ResultsPanel::Flags)->toolTip().contains(QStringLiteral("6.2 px")));
  // The box still apart after registration: flagged, with the measured figures in the tool tips.
  QCOMPARE(panel.table()->item(7, ResultsPanel::Pair)->text(), QStringLiteral("5 → 4"));
  QCOMPARE(panel.table()->item(7, ResultsPanel::Flags)->text(), QStringLiteral("misaligned"));
  QVERIFY(panel.table()->item(7, ResultsPanel::Flags)->toolTip().contains(QStringLiteral("5.3 px apart")));
  // (no translator here: the English plural forms come from wsistack_en.ts, PluralFormsTest)
  const QString apart = panel.table()->item(7, ResultsPanel::Agreement)->toolTip();
  QVERIFY2(
      apart.contains(QStringLiteral("5.3 px (median of 6 block")) && apart.contains(QStringLiteral("7.0 px at most")),
      qPrintable(apart));
  QVERIFY(
      panel.table()->item(6, ResultsPanel::Agreement)->toolTip().contains(QStringLiteral("0.8 px (median of 1 block")));
  QCOMPARE(panel.table()->item(6, ResultsPanel::Flags)->text(), QStringLiteral("deformed"));
  QCOMPARE(panel.table()->item(5, ResultsPanel::Flags)->text(), QString());
  // The tissue check's flag reads as deformed, its note in the tool tip.
  int tissueRows = 0;
  for (int row = 0; row < panel.table()->rowCount(); ++row) {
    const QTableWidgetItem* flags = panel.table()->item(row, ResultsPanel::Flags);
    if (!flags->toolTip().contains(QStringLiteral("tissue check: an affine fit moves the tissue"))) continue;
    ++tissueRows;
    QCOMPARE(flags->text(), QStringLiteral("deformed"));
    QCOMPARE(panel.table()->item(row, ResultsPanel::Roi)->text(), QStringLiteral("vessel 2"));
    const QString measured = panel.table()->item(row, ResultsPanel::Agreement)->toolTip();
    QVERIFY2(measured.contains(QStringLiteral("central half 6.4 px from this result")), qPrintable(measured));
  }
  QCOMPARE(tissueRows, 1);
  const auto series = panel.chart()->series();
  QCOMPARE(series.size(), 2);
  auto* first = qobject_cast<QLineSeries*>(series[0]);
  QVERIFY(first);
  QCOMPARE(first->name(), QStringLiteral("vessel 1 (generator truth)"));
  QCOMPARE(first->pen().color(), RoiModel::paletteColour(0));  // the ROI boxes' colour
  QCOMPARE(qobject_cast<QLineSeries*>(series[1])->pen().color(), RoiModel::paletteColour(1));
  QCOMPARE(first->count(), 4);
  QCOMPARE(first->at(2), QPointF(3, 0.85));
  QCOMPARE(qobject_cast<QLineSeries*>(series[1])->count(), 3);  // the NaN pair is left out
  const QString text = panel.summaryText();
  QVERIFY2(text.contains(QStringLiteral("vessel 1 (generator truth): Dice 0.875 ± 0.056 (4 pairs)")), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("vessel 2 (generator truth): Dice 0.750 ± 0.041 (3 pairs)")), qPrintable(text));
  QVERIFY(!text.contains(QStringLiteral("drop")));  // the usual scatter is not a drop
  QVERIFY2(text.contains(QStringLiteral("12.3 s")), qPrintable(text));
  panel.resize(820, 640);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  std::filesystem::create_directories(WSI_SCREENSHOT_DIR);
  QVERIFY(panel.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/results-panel-synthetic.png")));
  panel.clear();
  QCOMPARE(panel.table()->rowCount(), 0);
  QCOMPARE(panel.chart()->series().size(), 0);
}

void ResultsPanelTest::noDiceStillShowsTheTable() {
  ResultsPanel panel;
  panel.setResult(fakeRegistration(3, 1));
  QCOMPARE(panel.table()->rowCount(), 2);
  QCOMPARE(panel.chart()->series().size(), 0);
  QVERIFY(panel.summaryText().contains(QStringLiteral("no lumen masks")));
}

// A fold through the lumen: one pair's Dice far below the ROI's median is flagged in the table,
// the summary and the chart; the masks' series is labelled with where the masks came from.
void ResultsPanelTest::flagsDiceDrops() {
  const auto reg = fakeRegistration(6, 1);
  DiceSeries segmented;
  segmented.roi = "vessel 1";
  segmented.source = DiceSource::Segmented;
  segmented.edited = true;
  segmented.values = {0.93, 0.95, 0.72, 0.94, 0.92};
  segmented.drops = diceDrops(segmented.values);
  QCOMPARE(segmented.drops, std::vector<int>{2});
  QVERIFY(diceDrops({0.9, 0.8, 0.85, 0.95}).empty());
  QVERIFY(diceDrops({0.9, 0.2}).empty());  // too few pairs to call one a drop
  ResultsPanel panel;
  panel.showResult(reg, {segmented}, QStringLiteral("This result is out of date: the ROIs changed"));
  QCOMPARE(panel.staleText(), QStringLiteral("This result is out of date: the ROIs changed"));
  int dropRow = -1;
  for (int row = 0; row < panel.table()->rowCount(); ++row)
    if (panel.table()->item(row, ResultsPanel::Pair)->text() == QStringLiteral("4 → 3")) dropRow = row;
  QVERIFY(dropRow >= 0);
  QVERIFY2(panel.table()->item(dropRow, ResultsPanel::Flags)->text().contains(QStringLiteral("Dice drop")),
           qPrintable(panel.table()->item(dropRow, ResultsPanel::Flags)->text()));
  QVERIFY(panel.table()->item(dropRow, ResultsPanel::Flags)->toolTip().contains(QStringLiteral("median 0.93")));
  QVERIFY(!panel.table()->item(0, ResultsPanel::Flags)->text().contains(QStringLiteral("Dice drop")));
  QVERIFY2(panel.summaryText().contains(QStringLiteral("vessel 1 (segmented, edited): Dice")),
           qPrintable(panel.summaryText()));
  QVERIFY2(panel.summaryText().contains(QStringLiteral("Dice drop at pair 3–4")), qPrintable(panel.summaryText()));
  QCOMPARE(panel.chart()->series().size(), 2);  // the line and the drop markers
  panel.resize(820, 640);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  QVERIFY(panel.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/results-panel-dice-drop.png")));
}

QTEST_MAIN(ResultsPanelTest)
#include "ResultsPanelTest.moc"
