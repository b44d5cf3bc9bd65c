// The merged field for other tools: per section a displacement image (MetaImage, 2 float
// components) and a DeformationFieldTransform TransformParameters file that makes transformix
// resample the section through it; field.json says what each field holds. docs/file-formats.md.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/Error.h"
#include "core/export/ElastixExport.h"
#include "core/export/ExportSteps.h"
#include "core/io/SlideFactory.h"

namespace wsi::exportdetail {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

cv::Point2d unitFor(const std::string& file, ElastixUnit unit) {
  if (unit == ElastixUnit::Pixel) return {1, 1};
  const SlidePtr s = openSlide(file);
  const auto mx = s->mppX(), my = s->mppY();
  if (!mx) throw UsageError(file, "field unit um/mm needs the slide's µm per pixel, which it does not say");
  const double f = unit == ElastixUnit::Millimetre ? 1e-3 : 1.0;
  return {*mx * f, my.value_or(*mx) * f};
}

// The displacement image of `field`: node (i, j) at physical (i, j)·step·unitRef holds
// toSection(node)·unitMoving − node·unitRef, sampled every `step` px. ITK interpolates it
// bilinearly: the whole-tissue part is affine and comes back exactly; the residual does too except
// in the cells a box edge crosses (our own grid has node lines on the box edges, this one cannot).
void writeDisplacement(OutputFolder& folder, const std::string& stem, const SectionField& field, cv::Point2d unitRef,
                       cv::Point2d unitMoving) {
  const double step = field.step();
  const int nx = int(std::ceil(field.frame().width / step)) + 1, ny = int(std::ceil(field.frame().height / step)) + 1;
  const std::string raw = stem + ".raw", mhd = stem + ".mhd";
  {
    std::ofstream out(folder.begin(raw), std::ios::binary);
    std::vector<float> row(size_t(nx) * 2);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const Eigen::Vector2d y(field.frame().x + i * step, field.frame().y + j * step);
        const Eigen::Vector2d s = field.toSection(y);
        row[size_t(2 * i)] = float(s.x() * unitMoving.x - y.x() * unitRef.x);
        row[size_t(2 * i + 1)] = float(s.y() * unitMoving.y - y.y() * unitRef.y);
      }
      out.write(reinterpret_cast<const char*>(row.data()), std::streamsize(row.size() * sizeof(float)));
    }
    if (!out) throw IoError(folder.target(raw), "cannot write the displacement image");
  }
  folder.finish(raw);
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 2\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
    << "TransformMatrix = 1 0 0 1\n"
    << "Offset = " << num(field.frame().x * unitRef.x) << ' ' << num(field.frame().y * unitRef.y) << '\n'
    << "ElementSpacing = " << num(step * unitRef.x) << ' ' << num(step * unitRef.y) << '\n'
    << "DimSize = " << nx << ' ' << ny << "\nElementNumberOfChannels = 2\nElementType = MET_FLOAT\n"
    << "ElementDataFile = " << raw << '\n';
  folder.writeText(mhd, h.str());
}

Json fieldSummary(const SectionField& f, size_t k, const std::string& file) {
  Json kept = Json::array();
  for (const FieldPull& p : f.pulls()) kept.push_back(p.roi);
  return {{"index", k},
          {"file", file},
          {"pulls", kept},
          {"notes", f.notes()},
          {"min_jacobian", f.minJacobian()},
          {"grid_step_px", f.step()},
          {"reach_px", f.reach()}};
}

}  // namespace

void writeFieldFiles(Context& c) {
  const StackTransforms& t = c.input.transforms;
  const cv::Size refSize = referenceSize(t);
  const cv::Point2d unitRef = unitFor(t.files[size_t(t.reference)], c.params.elastixUnit);
  Json sections = Json::array();
  for (size_t k = 0; k < t.files.size(); ++k) {
    c.progress.report(ProgressStage::ExportElastix, int(k), int(t.files.size()), "merged field");
    const SectionField f = mergedField(t, int(k), refSize, c.params.fieldParams);
    const cv::Point2d unitMoving = int(k) == t.reference ? unitRef : unitFor(t.files[k], c.params.elastixUnit);
    const std::string stem = "field." + std::to_string(k);
    writeDisplacement(c.folder, stem, f, unitRef, unitMoving);
    ElastixGrid grid{cv::Rect2d(0, 0, refSize.width, refSize.height), c.params.downsample, unitRef, unitMoving};
    // transformix opens the displacement image by this path: the final one (the folder keeps its name).
    c.folder.writeText("TransformParameters.field." + std::to_string(k) + ".txt",
                       elastixFieldParameters(c.folder.target(stem + ".mhd"), grid));
    for (const std::string& n : f.notes()) c.result.warnings.push_back("section " + std::to_string(k + 1) + ": " + n);
    sections.push_back(fieldSummary(f, k, t.files[k]));
  }
  c.folder.writeText("field.json", dumpJson(Json{{"format", "wsistack-field"},
                                                 {"format_version", 1},
                                                 {"reference", t.reference},
                                                 {"unit", toString(c.params.elastixUnit)},
                                                 {"params", c.params.fieldParams},
                                                 {"sections", sections}}));
  c.progress.report(ProgressStage::ExportElastix, int(t.files.size()), int(t.files.size()), "merged field");
}

}  // namespace wsi::exportdetail
