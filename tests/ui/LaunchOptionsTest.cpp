// wsistack's command line (ui/main/LaunchOptions): stack paths and --roi boxes, whose syntax is the
// CLI's (core/common/RoiBoxText.h), plus the GUI's smallest ROI side.
#include <QTest>

#include "ui/main/LaunchOptions.h"

using namespace wsi::ui;

class LaunchOptionsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void parsesCommandLine();
};

void LaunchOptionsTest::parsesCommandLine() {
  const LaunchOptions ok =
      parseLaunchArguments({QStringLiteral("/data/stack"), QStringLiteral("--roi"),
                            QStringLiteral("10,20,300,400,vessel A"), QStringLiteral("--roi=1,2,30,40")});
  QVERIFY(ok.error.isEmpty());
  QCOMPARE(ok.paths, QStringList{QStringLiteral("/data/stack")});
  QCOMPARE(ok.rois.size(), size_t(2));
  QCOMPARE(ok.rois[0].box0, QRect(10, 20, 300, 400));
  QCOMPARE(ok.rois[0].name, QStringLiteral("vessel A"));
  QCOMPARE(ok.rois[1].box0, QRect(1, 2, 30, 40));
  QCOMPARE(ok.rois[1].name, QStringLiteral("ROI 2"));  // unnamed: as the CLI names it (defaultRoiName)
  // A default never repeats a name given to another box.
  const LaunchOptions clash =
      parseLaunchArguments({QStringLiteral("--roi=1,2,30,40"), QStringLiteral("--roi=5,6,30,40,ROI 1")});
  QCOMPARE(clash.rois.at(0).name, QStringLiteral("ROI 2"));
  QCOMPARE(clash.rois.at(1).name, QStringLiteral("ROI 1"));
  // A box that could not be registered is refused with the limit (no 0 × 0 or 3 × 4 px ROI).
  for (const char* tiny : {"1,2,0,0", "1,2,3,4"})
    QVERIFY2(!parseLaunchArguments({QStringLiteral("--roi"), QLatin1String(tiny)}).error.isEmpty(), tiny);
  // The box syntax is the CLI's (core/common/RoiBoxText.h): the same messages, a name may hold commas.
  QCOMPARE(parseLaunchArguments({QStringLiteral("--roi"), QStringLiteral("1,2,x,4")}).error,
           QStringLiteral("--roi 1,2,x,4: 'x' is not a whole number"));
  QVERIFY(parseLaunchArguments({QStringLiteral("--roi"), QStringLiteral("-5,2,30,40")})
              .error.contains(QStringLiteral("must not be negative")));
  const LaunchOptions comma =
      parseLaunchArguments({QStringLiteral("--roi"), QStringLiteral(" 1, 2, 30, 40, artery, left")});
  QVERIFY2(comma.error.isEmpty(), qPrintable(comma.error));
  QCOMPARE(comma.rois.at(0).name, QStringLiteral("artery, left"));
  QCOMPARE(comma.rois.at(0).box0, QRect(1, 2, 30, 40));
  QVERIFY(parseLaunchArguments({QStringLiteral("--roi")}).error.contains(QStringLiteral("--roi")));
  QVERIFY(parseLaunchArguments({QStringLiteral("--frobnicate")}).error.contains(QStringLiteral("--frobnicate")));
}

QTEST_MAIN(LaunchOptionsTest)
#include "LaunchOptionsTest.moc"
