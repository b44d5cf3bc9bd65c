// Importing lumen masks in the GUI (File ▸ Import Lumen Masks…): whole-slide masks of a generated
// stack, matched by a name pattern with {roi}, land in the registered ROI frame like the
// generator's truth (Dice > 0.95 per section), become the session's "imported" masks with their
// Dice in the Results tab, and the report says which file each section got; files chosen in
// section order with one missing leave that section without a mask and say so.
#include <QDir>
#include <QPlainTextEdit>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Progress.h"
#include "core/export/TruthMasks.h"
#include "core/metrics/Dice.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/lumen/ImportActions.h"
#include "ui/lumen/MaskImportDialog.h"
#include "ui/lumen/MaskImportJob.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/results/ResultsPanel.h"

using namespace wsi;
using namespace wsi::ui;

class MaskImportTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void importsAFolderByPattern();
  void importsChosenFilesInOrder();

 private:
  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-maskimport-XXXXXX")};
  GroundTruth m_truth;
  std::shared_ptr<StackRegistration> m_reg;
  QString m_maskDir;
};

void MaskImportTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  const std::string dir = m_tmp.filePath(QStringLiteral("tiny")).toStdString();
  generateStack(synthPreset("tiny"), dir, Progress::none());
  m_truth = readGroundTruth(dir);
  m_reg = sessiontest::registrationFromTruth(m_truth);
  // What a pathologist brings: per slide and vessel a whole-slide mask at half of level 0.
  m_maskDir = m_tmp.filePath(QStringLiteral("masks"));
  QDir().mkpath(m_maskDir);
  for (const TruthSection& s : m_truth.sections) {
    const QString stem = QFileInfo(QString::fromStdString(s.file)).completeBaseName();
    for (const TruthVesselSection& v : s.vessels) {
      cv::Mat full(1024, 1024, CV_8UC1, cv::Scalar(0));
      const cv::Mat part = cv::imread(v.maskPath, cv::IMREAD_GRAYSCALE);
      const cv::Rect where = cv::Rect(v.maskOffset, part.size()) & cv::Rect(0, 0, 1024, 1024);
      part(where - v.maskOffset).copyTo(full(where));
      cv::Mat quarter;
      cv::resize(full, quarter, {512, 512}, 0, 0, cv::INTER_AREA);
      cv::imwrite((m_maskDir + QLatin1Char('/') + stem + QLatin1Char('_') + QString::fromStdString(v.id) + ".png")
                      .toStdString(),
                  quarter > 127);
    }
  }
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
}

void MaskImportTest::importsAFolderByPattern() {
  MainWindow w;
  auto* docks = new RegistrationDocks(w);
  auto* actions = new ImportActions(w);
  w.resize(1300, 850);
  w.show();
  QVERIFY(!actions->maskImportAction()->isEnabled());  // no result yet
  QVERIFY(sessiontest::attachResult(w, m_reg));
  QVERIFY(actions->maskImportAction()->isEnabled());
  MaskImportDialog* dialog = actions->openMaskImport();
  QVERIFY(dialog);
  dialog->setFolder(m_maskDir);
  dialog->setPattern(QStringLiteral("{stem}_{roi}.png"));
  dialog->setFrame(QStringLiteral("full-slide"));
  QSignalSpy done(dialog, &MaskImportDialog::importFinished);
  QVERIFY(dialog->startImport());
  QVERIFY(w.session()->isRunning(Work::MaskImport));
  QVERIFY(done.wait(60000));
  QVERIFY2(done.at(0).at(0).toBool(), qPrintable(dialog->reportText()));
  QVERIFY(!w.session()->isRunning(Work::MaskImport));
  const QString report = dialog->reportText();
  qInfo().noquote() << report;
  QVERIFY2(
      report.contains(QStringLiteral("section-01_") + QString::fromStdString(m_reg->rois[0].name) + ".png — matched"),
      qPrintable(report));
  const Session& s = *w.session();
  QCOMPARE(s.lumen().size(), m_reg->rois.size());
  StackTransforms t;
  t.files = m_reg->files;
  t.rois = m_reg->rois;
  t.finalToRef = m_reg->finalToRef;
  for (size_t r = 0; r < s.lumen().size(); ++r) {
    const LumenEntry& e = s.lumen()[r];
    QVERIFY(e.origin == MaskOrigin::Imported);
    const RegisteredMasks truth = registeredTruthMasks(m_truth, t, int(r), e.masks.downsample);
    for (size_t k = 0; k < e.masks.sections.size(); ++k) {
      const double d = dice(e.masks.sections[k], truth.sections[k]);
      QVERIFY2(d > 0.95, qPrintable(QStringLiteral("ROI %1 section %2: Dice %3").arg(r).arg(k).arg(d)));
    }
  }
  QVERIFY(w.isWindowModified());
  QVERIFY2(docks->resultsPanel()->summaryText().contains(QStringLiteral("(imported): Dice")),
           qPrintable(docks->resultsPanel()->summaryText()));
  QVERIFY(dialog->grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/mask-import-dialog.png")));
  dialog->close();
}

void MaskImportTest::importsChosenFilesInOrder() {
  MainWindow w;
  new RegistrationDocks(w);
  QVERIFY(sessiontest::attachResult(w, m_reg));
  MaskImportDialog dialog(*w.session());
  const QString roi = QString::fromStdString(m_reg->rois[0].name);
  QStringList files;
  for (int k = 0; k < 3; ++k)  // the fourth section's mask is missing
    files << m_maskDir + QStringLiteral("/section-0%1_%2.png").arg(k + 1).arg(roi);
  dialog.setFiles(files);
  dialog.setRoi(roi);
  QSignalSpy done(&dialog, &MaskImportDialog::importFinished);
  QVERIFY(dialog.startImport());
  QVERIFY(done.wait(60000));
  QVERIFY2(done.at(0).at(0).toBool(), qPrintable(dialog.reportText()));
  QVERIFY2(dialog.reportText().contains(QStringLiteral("no file (only 3 file(s) chosen)")),
           qPrintable(dialog.reportText()));
  const Session& s = *w.session();
  QCOMPARE(s.lumen().size(), size_t(1));
  QCOMPARE(s.lumen()[0].masks.roiName, m_reg->rois[0].name);
  QVERIFY(cv::countNonZero(s.lumen()[0].masks.sections[0]) > 100);
  QVERIFY(s.lumen()[0].masks.sections[3].empty());  // no file: no mask (not an empty lumen)
  QVERIFY(QString::fromStdString(s.lumen()[0].notes[3]).contains(QStringLiteral("no file")));
  // A file that does not fit the slide is an error naming it; nothing changes.
  const QString wrong = m_tmp.filePath(QStringLiteral("wrong.png"));
  cv::imwrite(wrong.toStdString(), cv::Mat(100, 300, CV_8UC1, cv::Scalar(255)));
  dialog.setFiles({wrong, wrong, wrong, wrong});
  QVERIFY(dialog.startImport());
  QVERIFY(done.wait(60000));
  QVERIFY(!done.last().at(0).toBool());
  QVERIFY2(dialog.reportText().contains(QStringLiteral("wrong.png")), qPrintable(dialog.reportText()));
  QCOMPARE(s.lumen().size(), size_t(1));
  QVERIFY(s.lumen()[0].masks.sections[3].empty());
}

QTEST_MAIN(MaskImportTest)
#include "MaskImportTest.moc"
