// Lumen masks and their Dice in the project: segmented masks with a brush edit are saved with the
// project and come back pixel for pixel with where they came from; the Results tab shows the Dice
// of the masks the session has, labelled (segmented, edited / generator truth), and flags the pair
// whose Dice drops well below the median; the reopened session is not modified.
#include <QDir>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgproc.hpp>

#include "core/common/Progress.h"
#include "core/export/TruthMasks.h"
#include "core/project/Project.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/project/ProjectController.h"
#include "ui/results/ResultsPanel.h"

using namespace wsi;
using namespace wsi::ui;

class ProjectLumenTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void masksAndDiceSurviveSaveAndReopen();

 private:
  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-lumen-XXXXXX")};
  GroundTruth m_truth;
  std::shared_ptr<StackRegistration> m_reg;
};

void ProjectLumenTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("WSIStackTest"));
  QCoreApplication::setApplicationName(QStringLiteral("wsistack-lumen-test"));
  const std::string dir = m_tmp.filePath(QStringLiteral("tiny")).toStdString();
  generateStack(synthPreset("tiny"), dir, Progress::none());
  m_truth = readGroundTruth(dir);
  m_reg = sessiontest::registrationFromTruth(m_truth);  // the generator's masks will be the "segmented" ones
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
}

void ProjectLumenTest::masksAndDiceSurviveSaveAndReopen() {
  const QString path = m_tmp.filePath(QStringLiteral("lumen.wsiproj"));
  std::vector<RegisteredMasks> saved;
  QString savedSummary;
  {
    MainWindow w;
    auto* docks = new RegistrationDocks(w);
    auto* project = new ProjectController(w);
    w.resize(1300, 850);
    w.show();
    std::vector<std::vector<double>> truthDice(m_reg->rois.size(), {0.9, 0.91, 0.92});
    truthDice[0] = {0.97, 0.96, 0.95};
    QVERIFY(sessiontest::attachResult(w, m_reg, truthDice));
    StackTransforms t;
    t.files = m_reg->files;
    t.rois = m_reg->rois;
    t.finalToRef = m_reg->finalToRef;
    std::vector<RegisteredMasks> masks;
    for (size_t r = 0; r < m_reg->rois.size(); ++r) masks.push_back(registeredTruthMasks(m_truth, t, int(r), 2));
    QVERIFY(sessiontest::attachMasks(w, masks));
    // A fold through the lumen of ROI 1 in the last section: most of its lumen painted out.
    RegisteredMasks edited = masks[0];
    edited.sections[3] = masks[0].sections[3].clone();
    const cv::Rect lumen = cv::boundingRect(edited.sections[3]);
    cv::rectangle(edited.sections[3], cv::Rect(lumen.x, lumen.y, lumen.width * 2 / 3, lumen.height), cv::Scalar(0),
                  cv::FILLED);
    std::vector<RegisteredMasks> now = masks;
    now[0] = edited;
    w.session()->setEditedMasks(now);
    QVERIFY(w.session()->lumen()[0].edited);
    QVERIFY(!w.session()->lumen()[1].edited);
    QVERIFY(w.isWindowModified());
    // The Results tab: the masks' Dice per ROI, labelled, then the generator truth's; the edited pair flagged.
    const QString summary = docks->resultsPanel()->summaryText();
    qInfo().noquote() << summary;
    const QString first = QString::fromStdString(m_reg->rois[0].name);
    QVERIFY2(summary.contains(first + QStringLiteral(" (segmented, edited): Dice")), qPrintable(summary));
    QVERIFY2(summary.contains(first + QStringLiteral(" (generator truth): Dice 0.960")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Dice drop at pair 3–4")), qPrintable(summary));
    QCOMPARE(int(docks->resultsPanel()->dice().size()), int(2 * m_reg->rois.size()));
    docks->resultsPanel()->parentWidget()->raise();  // the Results tab
    QTest::qWait(200);
    QVERIFY(w.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/results-lumen-dice.png")));
    project->setAskPath([](bool, const QString&) { return QString(); });
    QVERIFY(project->saveAs(path));
    QVERIFY(!w.isWindowModified());
    saved = w.session()->lumenMasks();
    savedSummary = summary;
  }
  const Project onDisk = loadProject(path.toStdString());
  QCOMPARE(onDisk.result->lumen.size(), saved.size());
  QCOMPARE(onDisk.result->lumen[0].origin, std::string("segmented"));
  QVERIFY(onDisk.result->lumen[0].edited);

  MainWindow w;
  auto* docks = new RegistrationDocks(w);
  auto* project = new ProjectController(w);
  project->setShowMessage([](const QString&, const QString& text) { QFAIL(qPrintable(text)); });
  w.resize(1300, 850);
  w.show();
  QVERIFY(project->openProject(path));
  const Session& s = *w.session();
  QCOMPARE(s.lumen().size(), saved.size());
  for (size_t r = 0; r < saved.size(); ++r) {
    QCOMPARE(s.lumen()[r].masks.roiName, saved[r].roiName);
    QVERIFY(s.lumen()[r].origin == MaskOrigin::Segmented);
    for (size_t k = 0; k < saved[r].sections.size(); ++k)
      QCOMPARE(cv::norm(s.lumen()[r].masks.sections[k], saved[r].sections[k], cv::NORM_L1), 0.0);
  }
  QVERIFY(s.lumen()[0].edited);
  QVERIFY(!s.isStale());
  QCOMPARE(docks->resultsPanel()->summaryText(), savedSummary);
  QTRY_VERIFY(!w.isWindowModified());
}

QTEST_MAIN(ProjectLumenTest)
#include "ProjectLumenTest.moc"
