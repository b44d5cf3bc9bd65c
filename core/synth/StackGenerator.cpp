#include "core/synth/StackGenerator.h"

#include <chrono>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "core/common/Error.h"
#include "core/io/PyramidTiffWriter.h"
#include "core/synth/GroundTruth.h"
#include "core/synth/SectionRenderer.h"

namespace wsi {
namespace fs = std::filesystem;

namespace {

void writeSection(const synth::SectionModel& m, const std::string& path, Progress& progress) {
  const SynthParams& p = m.block().params();
  PyramidTiffWriter::Options opt;
  opt.tileSize = p.tileSize;
  opt.jpegQuality = p.jpegQuality;
  opt.mpp = p.mpp;
  opt.description = "wsistack-synth " + synth::sectionName(m.index()) + " seed " + std::to_string(p.seed);
  PyramidTiffWriter writer(path, p.width, p.height, opt);
  const int bh = writer.bandHeight(), bands = (p.height + bh - 1) / bh;
  cv::Mat band;
  for (int b = 0; b < bands; ++b) {
    progress.report(ProgressStage::Synth, b, bands, synth::sectionName(m.index()));
    const cv::Rect rect(0, b * bh, p.width, std::min(bh, p.height - b * bh));
    synth::renderSection(m, rect, band);
    writer.writeBand(band);
  }
  writer.finish();
}

void writeMask(const std::string& path, const cv::Mat& mask) {
  const std::string part = path + ".part.png";
  if (!cv::imwrite(part, mask)) throw IoError(path, "cannot write the mask");
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec) throw IoError(path, "cannot rename the mask into place: " + ec.message());
}

}  // namespace

SynthGroundTruthSummary generateStack(const SynthParams& params, const std::string& outDir, Progress& progress) {
  const std::vector<std::string> problems = params.validate();
  if (!problems.empty()) {
    std::string msg = "invalid parameters:";
    for (const auto& pr : problems) msg += "\n  " + pr;
    throw UsageError("synth", msg);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(fs::path(outDir) / "masks", ec);
  if (ec) throw IoError(outDir, "cannot create the output folder: " + ec.message());
  const synth::TissueBlock block(params);
  synth::GroundTruthBuilder builder(block);
  SynthGroundTruthSummary summary;
  summary.outDir = outDir;
  summary.sections = params.sections;
  summary.width = params.width, summary.height = params.height;
  summary.vessels = int(block.tubes().size());
  for (int i = 0; i < params.sections; ++i) {
    const synth::SectionModel m(block, i);
    const std::string name = synth::sectionName(i);
    const std::string file = (fs::path(outDir) / (name + ".tif")).string();
    writeSection(m, file, progress);
    std::vector<SynthVesselMask> masks;
    builder.addSection(m, masks);
    for (const auto& mk : masks)
      writeMask((fs::path(outDir) / "masks" / (name + "_" + mk.id + ".png")).string(), mk.mask);
    summary.files.push_back(file);
    summary.artefacts += int(m.artefacts().size());
  }
  progress.report(ProgressStage::Synth, params.sections, params.sections, "ground truth");
  writeJsonFile((fs::path(outDir) / "ground_truth.json").string(), builder.finish());
  writeJsonFile((fs::path(outDir) / "synth_params.json").string(), Json(params));
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace wsi
