#pragma once
// ProjectTest's window and hand-made registration: the main window as app/gui/main.cpp builds it,
// with the project controller's questions answered by the test, and a registration as the worker
// would deliver it.
#include <QFile>
#include <QStringList>
#include <QWindow>
#include <QtTest>
#include <memory>

#include "core/register/StackRegistrar.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/project/ProjectController.h"
#include "ui/register/RegisterPanel.h"

namespace wsi::ui::projecttest {

// A window as app/gui/main.cpp builds it, with the controller's questions answered by the test.
struct App {
  MainWindow window;
  RegistrationDocks* docks = new RegistrationDocks(window);
  ProjectController* project = new ProjectController(window);
  ProjectController::CloseAnswer answer = ProjectController::CloseAnswer::Cancel;
  int asked = 0;
  QStringList messages;

  App() {
    project->setAskSave([this](const QString&) {
      ++asked;
      return answer;
    });
    project->setShowMessage([this](const QString&, const QString& text) { messages << text; });
    project->setAskPath([](bool, const QString&) { return QString(); });  // no dialog in tests
    docks->registerPanel()->setQuiet(true);
    window.resize(1300, 850);
    window.show();
  }
  // The title as the window system shows it ("[*]" resolved).
  QString shownTitle() const { return window.windowHandle() ? window.windowHandle()->title() : QString(); }
  QStringList order() const {
    QStringList out;
    for (size_t i = 0; i < window.stack()->size(); ++i) out << QString::fromStdString(window.stack()->slice(i).path());
    return out;
  }
};

// A registration as the worker would deliver it, with distinct transforms per slice and ROI.
inline std::shared_ptr<const StackRegistration> syntheticRegistration(const MainWindow& w) {
  auto reg = std::make_shared<StackRegistration>();
  for (size_t i : w.stack()->activeIndices()) reg->files.push_back(w.stack()->slice(i).path());
  reg->rois = w.rois();
  const size_t n = reg->files.size();
  reg->sizes0.assign(n, cv::Size(1024, 1024));
  reg->sliceStatus.assign(n, StageStatus::Ok);
  for (size_t i = 0; i < n; ++i) {
    Transform t = Transform::Identity();
    t(0, 2) = 3.5 * double(i);
    t(1, 2) = -2.25 * double(i);
    reg->wholeToRef.push_back(t);
  }
  for (size_t r = 0; r < reg->rois.size(); ++r) {
    std::vector<Transform> chain = reg->wholeToRef;
    for (size_t i = 1; i < n; ++i) chain[i](0, 1) = 0.01 * double(r + 1) * double(i);
    reg->regionalToRef.push_back(chain);
    reg->finalToRef.push_back(chain);
  }
  for (size_t k = 0; k + 1 < n; ++k) {
    PairReport p;
    p.fixed = int(k);
    p.moving = int(k + 1);
    p.regional.resize(reg->rois.size());
    p.fine.resize(reg->rois.size());
    reg->pairs.push_back(p);
  }
  reg->seconds = 12.5;
  return reg;
}

inline QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline void writeAll(const QString& path, const QByteArray& data) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(data);
}

}  // namespace wsi::ui::projecttest
