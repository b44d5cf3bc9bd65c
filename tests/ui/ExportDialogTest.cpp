// The Export dialog on a generated tiny stack with its true transforms as the registration: exports
// a ROI stack through the worker, asks before a non-empty folder, shows errors naming the folder,
// Cancel leaves nothing; File > Export… follows the window's registration; a view screenshot.
#include <QAction>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <fstream>

#include "core/common/Json.h"
#include "core/metrics/GroundTruth.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/export/ExportActions.h"
#include "ui/export/ExportDialog.h"
#include "ui/export/ExportWorker.h"
#include "ui/main/MainWindow.h"

using namespace wsi;
using namespace wsi::ui;

class ExportDialogTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void exportsRoiStack();
  void exportsTheMergedField();
  void asksBeforeANonEmptyFolder();
  void showsErrorsNamingTheFolder();
  void cancelLeavesNothing();
  void menuFollowsTheRegistration();

 private:
  std::shared_ptr<StackRegistration> registration(int repeat = 1) const;
  QString out(const QString& name) const { return m_tmp.path() + QStringLiteral("/") + name; }

  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-export-XXXXXX")};
  GroundTruth m_truth;
};

void ExportDialogTest::initTestCase() {
  QVERIFY(m_tmp.isValid());
  const std::string dir = (m_tmp.path() + QStringLiteral("/stack")).toStdString();
  generateStack(synthPreset("tiny"), dir, Progress::none());
  m_truth = readGroundTruth(dir);
}

// The truth as a registration; `repeat` > 1 repeats the sections (a long export to cancel).
std::shared_ptr<StackRegistration> ExportDialogTest::registration(int repeat) const {
  auto reg = std::make_shared<StackRegistration>();
  for (const auto& v : m_truth.vessels) reg->rois.push_back({v.id, v.roi});
  reg->finalToRef.resize(reg->rois.size());
  for (int r = 0; r < repeat; ++r)
    for (size_t i = 0; i < m_truth.sections.size(); ++i) {
      reg->files.push_back(m_truth.sections[i].file);
      reg->wholeToRef.push_back(m_truth.trueToRef(int(i), 0));
      for (auto& roi : reg->finalToRef) roi.push_back(reg->wholeToRef.back());
    }
  reg->regionalToRef = reg->finalToRef;
  reg->sliceStatus.assign(reg->files.size(), StageStatus::Ok);
  return reg;
}

void ExportDialogTest::exportsRoiStack() {
  auto in = std::make_shared<ExportInput>(exportInputFrom(*registration(), RegistrationParams{}));
  ExportDialog dialog(in);
  dialog.setFolder(out(QStringLiteral("roi")));
  dialog.choose(QStringLiteral("roi-stack"), QStringLiteral("ome-tiff"), 2,
                QString::fromStdString(in->transforms.rois[1].name));
  dialog.show();
  QSignalSpy done(&dialog, &ExportDialog::exportFinished);
  QVERIFY(dialog.startExport());
  QVERIFY(done.wait(20000));
  const QStringList files = done.at(0).at(0).toStringList();
  QCOMPARE(files.size(), 1);
  QCOMPARE(files[0],
           out(QStringLiteral("roi/roi-%1.ome.tif")).arg(QString::fromStdString(in->transforms.rois[1].name)));
  QVERIFY(QFile::exists(files[0]));
  QVERIFY2(dialog.statusText().contains(QStringLiteral("Exported 1 file")), qPrintable(dialog.statusText()));
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  dialog.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/export-dialog.png"));
}

// The merged field from the dialog: per section a displacement image, its elastix file, and field.json.
void ExportDialogTest::exportsTheMergedField() {
  auto reg = registration();
  reg->finalToRef[0][1] = compose(rigid(0, 15, -5), reg->wholeToRef[1]);  // ROI 1 pulls section 2
  auto in = std::make_shared<ExportInput>(exportInputFrom(*reg, RegistrationParams{}));
  ExportDialog dialog(in);
  dialog.setFolder(out(QStringLiteral("field")));
  dialog.choose(QStringLiteral("field"), QString(), 4);
  dialog.show();
  QSignalSpy done(&dialog, &ExportDialog::exportFinished);
  QVERIFY(dialog.startExport());
  QVERIFY(done.wait(20000));
  const QStringList files = done.at(0).at(0).toStringList();
  QCOMPARE(files.size(), 3 * int(reg->files.size()) + 1);
  QVERIFY(files.contains(out(QStringLiteral("field/field.1.mhd"))));
  QVERIFY(files.contains(out(QStringLiteral("field/TransformParameters.field.1.txt"))));
  const Json j = readJsonFile(out(QStringLiteral("field/field.json")).toStdString());
  QCOMPARE(j.at("sections").size(), reg->files.size());
  QVERIFY(!j.at("sections").at(1).at("pulls").empty());
  QVERIFY(j.at("sections").at(0).at("pulls").empty());  // the reference
}

void ExportDialogTest::asksBeforeANonEmptyFolder() {
  ExportDialog dialog(std::make_shared<ExportInput>(exportInputFrom(*registration(), RegistrationParams{})));
  const QString dir = out(QStringLiteral("nonempty"));
  QDir().mkpath(dir);
  std::ofstream((dir + QStringLiteral("/mine.txt")).toStdString()) << "keep";
  QString asked;
  bool agree = false;
  dialog.setConfirmOverwrite([&](const QString& folder) {
    asked = folder;
    return agree;
  });
  dialog.setFolder(dir);
  dialog.choose(QStringLiteral("transforms"));
  QVERIFY(!dialog.startExport());
  QCOMPARE(asked, dir);
  QCOMPARE(QDir(dir).entryList(QDir::Files).size(), 1);
  agree = true;
  QSignalSpy done(&dialog, &ExportDialog::exportFinished);
  QVERIFY(dialog.startExport());
  QVERIFY(done.wait(10000));
  QVERIFY(QFile::exists(dir + QStringLiteral("/transforms.json")));
  QVERIFY(QFile::exists(dir + QStringLiteral("/mine.txt")));
}

void ExportDialogTest::showsErrorsNamingTheFolder() {
  ExportDialog dialog(std::make_shared<ExportInput>(exportInputFrom(*registration(), RegistrationParams{})));
  std::ofstream(out(QStringLiteral("afile")).toStdString()) << "x";
  QString shown;
  dialog.setShowError([&](const QString& m) { shown = m; });
  const QString dir = out(QStringLiteral("afile/sub"));
  dialog.setFolder(dir);
  QSignalSpy failed(dialog.worker(), &ExportWorker::failed);
  QVERIFY(dialog.startExport());
  QVERIFY(failed.wait(10000));
  QVERIFY2(shown.contains(dir) && shown.contains(QStringLiteral("cannot create the export folder")), qPrintable(shown));
}

void ExportDialogTest::cancelLeavesNothing() {
  ExportDialog dialog(std::make_shared<ExportInput>(exportInputFrom(*registration(100), RegistrationParams{})));
  const QString dir = out(QStringLiteral("cancelled"));
  dialog.setFolder(dir);
  dialog.choose(QStringLiteral("whole-stack"), QStringLiteral("tiff"), 1);
  QSignalSpy cancelled(dialog.worker(), &ExportWorker::cancelled);
  QSignalSpy progress(dialog.worker(), &ExportWorker::progress);
  QVERIFY(dialog.startExport());
  QVERIFY(progress.wait(10000));  // running
  dialog.reject();                // the Cancel button while running
  QVERIFY(cancelled.wait(10000));
  QVERIFY(!QFileInfo::exists(dir));
  QVERIFY2(dialog.statusText().contains(QStringLiteral("nothing was written")), qPrintable(dialog.statusText()));
}

void ExportDialogTest::menuFollowsTheRegistration() {
  MainWindow window;
  auto* actions = new ExportActions(window);
  QVERIFY(!actions->exportAction()->isEnabled());
  QVERIFY(sessiontest::attachResult(window, registration()));
  QVERIFY(actions->exportAction()->isEnabled());
  QVERIFY(actions->currentInput());
  QCOMPARE(actions->currentInput()->transforms.files.size(), m_truth.sections.size());
  QVERIFY(sessiontest::attachResult(window, nullptr));
  QVERIFY(!actions->exportAction()->isEnabled());
  window.resize(800, 600);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  const QString png = out(QStringLiteral("view.png"));
  QVERIFY(actions->saveScreenshot(png));
  QVERIFY(!QFile::exists(png + QStringLiteral(".part")));
  QVERIFY(!QImage(png).isNull());
  QVERIFY(!actions->saveScreenshot(out(QStringLiteral("afile/view.png"))));
}

QTEST_MAIN(ExportDialogTest)
#include "ExportDialogTest.moc"
