#pragma once
// One small interface for progress and cancellation, with a console implementation here and a
// Qt one in ui/. Core functions take a Progress& and call check() between tiles, levels, slices.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "core/common/EnumNames.h"
#include "core/common/Error.h"

namespace wsi {

class CancelToken {
 public:
  void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> m_cancelled{false};
};

// What a long piece of work is doing; its name is what the CLI prints ("[register] 3/11 …") and the
// GUI compares the enum, never the text.
enum class ProgressStage {
  Synth,             // wsistack-cli synth: bands of one section (detail: the section)
  GroundTruth,       // … its ground truth
  Register,          // pairs of a stack
  FineRegistration,  // the fine stage of one pair
  Lumen,             // sections segmented
  Mesh,              // steps of one ROI's surface
  VesselVolume,      // sections stacked into the lumen volume
  CentreLine,        // branches traced
  VesselAnalysis,    // steps of one ROI's morphometry
  Suggest,           // candidate lumens scored
  Export,            // pages or files of one export (detail: the file)
  ExportElastix,     // elastix files (detail: the ROI or whole-tissue)
  ExportDice,        // the Dice report
  GeoJson,           // GeoJSON files read or written
  Import,            // GUI: ROIs whose masks are imported
  Sections,          // GUI: sections of one ROI's surface
  Vessel,            // GUI: ROIs whose surface is built
  Analysis,          // GUI: ROIs analysed
};
template <>
struct EnumNames<ProgressStage> {
  static constexpr std::pair<ProgressStage, std::string_view> names[] = {
      {ProgressStage::Synth, "synth"},
      {ProgressStage::GroundTruth, "ground truth"},
      {ProgressStage::Register, "register"},
      {ProgressStage::FineRegistration, "fine registration"},
      {ProgressStage::Lumen, "lumen"},
      {ProgressStage::Mesh, "mesh"},
      {ProgressStage::VesselVolume, "vessel volume"},
      {ProgressStage::CentreLine, "centre line"},
      {ProgressStage::VesselAnalysis, "vessel analysis"},
      {ProgressStage::Suggest, "suggest"},
      {ProgressStage::Export, "export"},
      {ProgressStage::ExportElastix, "export elastix"},
      {ProgressStage::ExportDice, "export dice"},
      {ProgressStage::GeoJson, "geojson"},
      {ProgressStage::Import, "import"},
      {ProgressStage::Sections, "sections"},
      {ProgressStage::Vessel, "vessel"},
      {ProgressStage::Analysis, "analysis"}};
};

// Sinks may be called from several worker threads at once and must be thread-safe.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // `done` of `total` units of `stage` are finished; `detail` names the current item (slice, level).
  virtual void report(ProgressStage stage, int done, int total, const std::string& detail) = 0;
};

class Progress {
 public:
  Progress() = default;
  Progress(ProgressSink* sink, const CancelToken* cancel) : m_sink(sink), m_cancel(cancel) {}

  // A do-nothing progress for callers that need none.
  static Progress& none() {
    static Progress p;
    return p;
  }

  bool cancelled() const { return m_cancel && m_cancel->cancelled(); }
  void check() const {
    if (cancelled()) throw Cancelled();
  }
  void report(ProgressStage stage, int done, int total, const std::string& detail = {}) const {
    check();
    if (m_sink) m_sink->report(stage, done, total, detail);
  }

 private:
  ProgressSink* m_sink = nullptr;
  const CancelToken* m_cancel = nullptr;
};

// Prints "stage: done/total detail" lines to stderr, throttled; used by the CLI.
class ConsoleProgress : public ProgressSink {
 public:
  explicit ConsoleProgress(bool quiet = false) : m_quiet(quiet) {}
  void report(ProgressStage stage, int done, int total, const std::string& detail) override;

 private:
  bool m_quiet;
  std::mutex m_mutex;
  ProgressStage m_lastStage{};
  bool m_any = false;
  double m_lastTime = 0;
};

}  // namespace wsi
