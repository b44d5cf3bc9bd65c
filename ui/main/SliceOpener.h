#pragma once
// Opens slides off the GUI thread (the first access reads the file header) and hands the opened
// SlidePtr, or the error message, back on the GUI thread.
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <functional>

#include "core/io/Stack.h"

namespace wsi::ui {

class SliceOpener : public QObject {
  Q_OBJECT
 public:
  using Done = std::function<void(SlidePtr slide, QString error)>;
  explicit SliceOpener(QObject* parent = nullptr);
  ~SliceOpener() override;

  // `done` runs on the GUI thread unless this opener is destroyed first.
  void open(const Slice& slice, Done done);

 private:
  QThreadPool m_pool;
};

}  // namespace wsi::ui
