#pragma once
// Shared by the AlignmentCheck*Test files: a generated tiny stack, a StackRegistration built from
// its ground-truth transforms (and an unregistered one with identities), ground-truth lumen masks
// in the registered ROI frame, and small image measures.
#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <memory>

#include <opencv2/imgcodecs.hpp>

#include "core/common/Progress.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/metrics/GroundTruth.h"
#include "core/register/StackRegistrar.h"
#include "core/register/WarpedRegion.h"
#include "core/synth/StackGenerator.h"
#include "core/synth/SynthParams.h"

namespace wsi::test {

struct CheckData {
  QTemporaryDir tmp{QDir::tempPath() + QStringLiteral("/wsistack-check-XXXXXX")};
  GroundTruth truth;
  std::shared_ptr<StackRegistration> registered, unregistered;
};

inline StackRegistration truthRegistration(const GroundTruth& truth, bool aligned) {
  StackRegistration r;
  r.reference = 0;
  const TruthVessel& v = truth.vessels.at(1);
  r.rois.push_back({v.id, v.roi});
  r.finalToRef.resize(1);
  r.regionalToRef.resize(1);
  for (size_t i = 0; i < truth.sections.size(); ++i) {
    r.files.push_back(truth.sections[i].file);
    r.sizes0.push_back({1024, 1024});
    const Transform t = aligned ? truth.trueToRef(int(i), 0) : Transform::Identity();
    r.wholeToRef.push_back(t);
    r.finalToRef[0].push_back(t);
    r.regionalToRef[0].push_back(t);
    r.sliceStatus.push_back(StageStatus::Ok);
  }
  for (int i = 1; i < int(truth.sections.size()); ++i) {
    PairReport p;
    p.fixed = i - 1;
    p.moving = i;
    p.regional.resize(1);
    p.fine.resize(1);
    if (i == 2) {  // flagged as the engine does for an ambiguous rotation search
      p.status = StageStatus::Fallback;
      p.whole.confidence = 0.01;
      p.lowWholeConfidence = true;
      p.message = "low whole-tissue confidence (0.010000): no clearly best rotation; check this pair";
    }
    if (i == 3) {
      LevelResult l;
      l.level = 0;
      l.matches = 2;
      l.status = StageStatus::Fallback;
      l.message = "too few matches (2)";
      l.issue = LevelIssue::FewMatches;
      p.regional[0].levels.push_back(l);
      p.regional[0].status = StageStatus::Fallback;
      p.status = StageStatus::Fallback;
    }
    r.pairs.push_back(p);
  }
  return r;
}

inline std::unique_ptr<CheckData> makeCheckData() {
  auto d = std::make_unique<CheckData>();
  const QString dir = d->tmp.filePath(QStringLiteral("tiny"));
  generateStack(synthPreset("tiny"), dir.toStdString(), Progress::none());
  d->truth = readGroundTruth(dir.toStdString());
  d->registered = std::make_shared<StackRegistration>(truthRegistration(d->truth, true));
  d->unregistered = std::make_shared<StackRegistration>(truthRegistration(d->truth, false));
  return d;
}

// The ground-truth lumen of the ROI's vessel in every section, warped into the ROI frame.
inline RegisteredMasks truthMasks(const CheckData& d, double downsample) {
  RegisteredMasks m;
  const RoiSpec& roi = d.registered->rois.at(0);
  m.roiName = roi.name;
  m.box0 = roi.box0;
  m.downsample = downsample;
  for (size_t i = 0; i < d.truth.sections.size(); ++i) {
    const TruthVesselSection* v = d.truth.sections[i].vessel(roi.name);
    if (!v) {
      m.sections.emplace_back();
      continue;
    }
    const cv::Mat mask = cv::imread(v->maskPath, cv::IMREAD_GRAYSCALE);
    m.sections.push_back(
        renderWarpedMask(mask, v->maskOffset, d.registered->finalToRef[0][i], downsample, cv::Rect2d(roi.box0)));
  }
  return m;
}

inline double nonWhiteFraction(const QImage& img) {
  qint64 n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb c = img.pixel(x, y);
      n += std::min({qRed(c), qGreen(c), qBlue(c)}) < 225;
    }
  return double(n) / std::max<qint64>(1, qint64(img.width()) * img.height());
}

inline double meanAbsDiff(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return 1e9;
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q));
    }
  return sum / (3.0 * a.width() * a.height());
}

inline qint64 countColour(const QImage& img, QRgb colour) {
  const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
  qint64 n = 0;
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) n += (rgb.pixel(x, y) & 0xffffff) == (colour & 0xffffff);
  return n;
}

inline void saveScreenshot(QWidget& w, const QString& name) {
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  w.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/") + name);
}

}  // namespace wsi::test
