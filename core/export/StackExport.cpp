// The registered image stacks: each section warped into the reference frame band by band (at most
// ~32 MB of pixels in memory) and appended to a TiffStackWriter.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "core/common/Error.h"
#include "core/export/ExportSteps.h"
#include "core/export/TiffStack.h"
#include "core/field/FieldRender.h"
#include "core/io/SlideFactory.h"
#include "core/lumen/LumenDice.h"
#include "core/register/WarpedRegion.h"

namespace wsi::exportdetail {
namespace {

struct Frame {
  cv::Rect2d rect0;  // reference level-0 px
  double mppX = 0, mppY = 0;
};

cv::Size frameSize(const Frame& f, double ds) {
  return {std::max(1, int(std::lround(f.rect0.width / ds))), std::max(1, int(std::lround(f.rect0.height / ds)))};
}

TiffStackLayout stackLayout(const Context& c, const Frame& f, int channels, const std::string& name) {
  const double ds = c.params.downsample;
  TiffStackLayout l;
  l.size = frameSize(f, ds);
  l.channels = channels;
  l.pages = int(c.input.transforms.files.size());
  l.pixelUmX = f.mppX * ds;
  l.pixelUmY = f.mppY * ds;
  l.spacingUm = c.params.sectionThicknessUm;
  l.format = c.params.format;
  l.deflate = c.params.deflate;
  l.name = name;
  return l;
}

SlidePtr openReference(const Context& c) {
  return openSlide(c.input.transforms.files.at(size_t(c.input.transforms.reference)));
}

// How a section reaches the reference frame: a matrix, or a merged field where it has one.
struct SectionMap {
  Transform toRef = Transform::Identity();
  const SectionField* field = nullptr;
};

// Output rows of `band` starting at reference level-0 point `origin0`, rendered in column blocks of
// at most `blockCols` px: a rotated section's source region then stays small even for wide pages.
void renderBand(const SlideSource& slide, const SectionMap& map, double ds, cv::Point2d origin0, int blockCols,
                cv::Mat& band, const Progress& progress) {
  for (int u = 0; u < band.cols; u += blockCols) {
    progress.check();
    const int cols = std::min(blockCols, band.cols - u);
    const cv::Rect2d r(origin0.x + u * ds, origin0.y, cols * ds, band.rows * ds);
    const cv::Mat block = map.field && !map.field->pulls().empty() ? renderThroughField(slide, *map.field, ds, r)
                                                                   : renderWarped(slide, map.toRef, ds, r);
    block.copyTo(band.colRange(u, u + cols));
  }
}

// One section: opened, rendered band by band; an unreadable slide becomes white pages and a warning.
void writeSection(Context& c, TiffStackWriter& w, const TiffStackLayout& l, const Frame& f, size_t k,
                  const SectionMap& toRef) {
  const std::string& file = c.input.transforms.files[k];
  const double ds = c.params.downsample;
  const int bandRows = std::max(1, int(c.params.bandMegabytes * 1048576.0 / (3.0 * l.size.width)));
  SlidePtr slide;
  try {
    slide = openSlide(file);
  } catch (const IoError& e) {
    c.result.warnings.push_back("section " + std::to_string(k + 1) + " written white: " + e.what());
  }
  for (int v = 0; v < l.size.height; v += bandRows) {
    c.progress.check();
    const int rows = std::min(bandRows, l.size.height - v);
    cv::Mat band(rows, l.size.width, CV_8UC3, cv::Scalar::all(255));
    if (slide) {
      try {
        renderBand(*slide, toRef, ds, cv::Point2d(f.rect0.x, f.rect0.y + v * ds), c.params.blockColumns, band,
                   c.progress);
      } catch (const IoError& e) {
        c.result.warnings.push_back("section " + std::to_string(k + 1) + " partly white: " + e.what());
        slide.reset();
      }
    }
    w.writeRows(band);
  }
}

// `fieldOf(k)`, when given, builds section k's merged field just before it is written (one field in
// memory at a time).
void writeStack(Context& c, const std::string& name, const Frame& f, const std::vector<Transform>& toRef,
                const std::function<SectionField(size_t)>& fieldOf = {}) {
  const TiffStackLayout l = stackLayout(c, f, 3, name);
  const std::string fileName = stackFileName(name, c.params);
  TiffStackWriter w(c.folder.begin(fileName), c.folder.target(fileName), l);
  const auto& files = c.input.transforms.files;
  for (size_t k = 0; k < files.size(); ++k) {
    c.progress.report(ProgressStage::Export, int(k), int(files.size()),
                      fileName + ": " + std::filesystem::path(files[k]).filename().string());
    SectionMap map{toRef[k], nullptr};
    SectionField field;
    if (fieldOf) {
      field = fieldOf(k);
      map.field = &field;
      for (const std::string& n : field.notes())
        c.result.warnings.push_back("section " + std::to_string(k + 1) + ": " + n);
    }
    writeSection(c, w, l, f, k, map);
  }
  w.close();
  c.folder.finish(fileName);
  c.progress.report(ProgressStage::Export, int(files.size()), int(files.size()), fileName);
}

Frame frameOf(const SlideSource& ref, const cv::Rect2d& rect0) {
  return {rect0, ref.mppX().value_or(0), ref.mppY().value_or(ref.mppX().value_or(0))};
}

}  // namespace

void writeRoiStack(Context& c, int roi) {
  const RoiSpec& spec = c.input.transforms.rois.at(size_t(roi));
  const Frame f = frameOf(*openReference(c), cv::Rect2d(spec.box0));
  writeStack(c, "roi-" + safeName(spec.name), f, c.input.transforms.finalToRef.at(size_t(roi)));
}

void writeWholeStack(Context& c) {
  const SlidePtr ref = openReference(c);
  const cv::Size s = ref->levelSize(0);
  const StackTransforms& t = c.input.transforms;
  std::function<SectionField(size_t)> fieldOf;
  if (c.params.field == SectionMapping::Merged)
    fieldOf = [&](size_t k) { return mergedField(t, int(k), s, c.params.fieldParams); };
  writeStack(c, "whole-stack", frameOf(*ref, cv::Rect2d(0, 0, s.width, s.height)), t.wholeToRef, fieldOf);
}

void writeMaskStack(Context& c, const RegisteredMasks& m) {
  const std::string name = "masks-" + safeName(m.roiName), fileName = stackFileName(name, c.params);
  TiffStackLayout l;
  l.size = m.maskSize();
  l.channels = 1;
  l.pages = int(m.sections.size());
  l.pixelUmX = m.mppX * m.downsample;
  l.pixelUmY = m.mppY * m.downsample;
  l.spacingUm = c.params.sectionThicknessUm;
  l.format = c.params.format;
  l.deflate = c.params.deflate;
  l.name = name;
  if (l.pages == 0) throw UsageError("export", "the masks of ROI '" + m.roiName + "' have no section");
  TiffStackWriter w(c.folder.begin(fileName), c.folder.target(fileName), l);
  for (size_t k = 0; k < m.sections.size(); ++k) {
    c.progress.report(ProgressStage::Export, int(k), l.pages, fileName);
    cv::Mat page = m.sections[k];
    if (page.empty()) {
      c.result.warnings.push_back(m.roiName + ": section " + std::to_string(k + 1) + " has no mask (written empty)");
      page = cv::Mat(l.size, CV_8UC1, cv::Scalar(0));
    }
    if (page.size() != l.size || page.type() != CV_8UC1)
      throw UsageError("export", m.roiName + ": mask " + std::to_string(k + 1) + " has the wrong size or type");
    w.writeRows(page);
  }
  w.close();
  c.folder.finish(fileName);
}

// dice.csv and dice.json of core/lumen's Dice report, through the export folder (atomic, undone on cancel).
void writeDiceCsv(Context& c, const std::vector<const RegisteredMasks*>& masks) {
  c.progress.report(ProgressStage::ExportDice, 0, 1);
  std::vector<RoiDice> dice;
  for (const RegisteredMasks* m : masks) dice.push_back(consecutiveDice(*m));
  c.folder.writeText("dice.csv", diceToCsv(dice));
  c.folder.writeText("dice.json", dumpJson(diceToJson(dice)));
  c.progress.report(ProgressStage::ExportDice, 1, 1);
}

}  // namespace wsi::exportdetail
