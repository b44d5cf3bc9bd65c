#include "core/export/ElastixExport.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/Error.h"
#include "core/export/ExportSteps.h"
#include "core/io/SlideFactory.h"

namespace wsi {
namespace {

std::string g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Transform scaling(cv::Point2d s) {
  Transform t = Transform::Identity();
  t(0, 0) = s.x;
  t(1, 1) = s.y;
  return t;
}

}  // namespace

namespace {

// The output grid of a TransformParameters file: size, spacing and origin in physical units.
struct PhysicalGrid {
  int w = 1, h = 1;
  cv::Point2d spacing, origin, centre;
};

PhysicalGrid physicalGrid(const ElastixGrid& grid) {
  const double ds = grid.downsample;
  PhysicalGrid p;
  p.w = std::max(1, int(std::lround(grid.rect0.width / ds)));
  p.h = std::max(1, int(std::lround(grid.rect0.height / ds)));
  p.spacing = {ds * grid.unitRef.x, ds * grid.unitRef.y};
  // Physical position of output pixel (0, 0)'s centre (Transform.h pixelScale: pixel j of a grid of
  // step ds is centred on level-0 ds·j + (ds − 1)/2).
  const double half = 0.5 * (ds - 1);
  p.origin = {(grid.rect0.x + half) * grid.unitRef.x, (grid.rect0.y + half) * grid.unitRef.y};
  p.centre = {p.origin.x + p.spacing.x * (p.w - 1) / 2, p.origin.y + p.spacing.y * (p.h - 1) / 2};
  return p;
}

// Everything after the transform's own lines: the images, the grid and the resampling.
std::string gridLines(const PhysicalGrid& p, const ElastixGrid& grid) {
  std::ostringstream s;
  s << "(InitialTransformParametersFileName \"NoInitialTransform\")\n(HowToCombineTransforms \"Compose\")\n"
    << "(FixedImageDimension 2)\n(MovingImageDimension 2)\n"
    << "(FixedInternalImagePixelType \"float\")\n(MovingInternalImagePixelType \"float\")\n"
    << "(Size " << p.w << ' ' << p.h << ")\n(Index 0 0)\n"
    << "(Spacing " << g(p.spacing.x) << ' ' << g(p.spacing.y) << ")\n"
    << "(Origin " << g(p.origin.x) << ' ' << g(p.origin.y) << ")\n(Direction 1 0 0 1)\n(UseDirectionCosines \"true\")\n"
    << "(ResampleInterpolator \"FinalBSplineInterpolator\")\n(FinalBSplineInterpolationOrder 1)\n"
    << "(Resampler \"DefaultResampler\")\n(DefaultPixelValue " << grid.defaultPixel << ")\n"
    << "(ResultImageFormat \"mhd\")\n(ResultImagePixelType \"unsigned char\")\n(CompressResultImage \"false\")\n";
  return s.str();
}

}  // namespace

std::string elastixParameters(const Transform& sliceToRef, const ElastixGrid& grid) {
  const PhysicalGrid p = physicalGrid(grid);
  const cv::Point2d centre = p.centre;
  // Fixed physical -> moving physical; elastix: T(x) = A (x - c) + t + c, so t = b + A c - c.
  const Transform m =
      scaling(grid.unitMoving) * sliceToRef.inverse() * scaling({1 / grid.unitRef.x, 1 / grid.unitRef.y});
  const double tx = m(0, 2) + m(0, 0) * centre.x + m(0, 1) * centre.y - centre.x;
  const double ty = m(1, 2) + m(1, 0) * centre.x + m(1, 1) * centre.y - centre.y;
  std::ostringstream s;
  s << "// WSIStack " WSI_VERSION ": reference frame (fixed) -> slice (moving), physical coordinates\n"
    << "(Transform \"AffineTransform\")\n(NumberOfParameters 6)\n"
    << "(TransformParameters " << g(m(0, 0)) << ' ' << g(m(0, 1)) << ' ' << g(m(1, 0)) << ' ' << g(m(1, 1)) << ' '
    << g(tx) << ' ' << g(ty) << ")\n"
    << "(CenterOfRotationPoint " << g(centre.x) << ' ' << g(centre.y) << ")\n"
    << gridLines(p, grid);
  return s.str();
}

std::string elastixFieldParameters(const std::string& fieldMhd, const ElastixGrid& grid) {
  std::ostringstream s;
  s << "// WSIStack " WSI_VERSION ": merged field, reference frame (fixed) -> slice (moving), physical coordinates\n"
    << "(Transform \"DeformationFieldTransform\")\n(NumberOfParameters 0)\n"
    << "(DeformationFieldFileName \"" << fieldMhd << "\")\n(DeformationFieldInterpolationOrder 1)\n"
    << gridLines(physicalGrid(grid), grid);
  return s.str();
}

namespace exportdetail {
namespace {

cv::Point2d unitOf(const SlideSource& slide, ElastixUnit unit) {
  if (unit == ElastixUnit::Pixel) return {1, 1};
  const auto mx = slide.mppX(), my = slide.mppY();
  if (!mx) throw UsageError(slide.path(), "elastix unit um/mm needs the slide's µm per pixel, which it does not say");
  const double f = unit == ElastixUnit::Millimetre ? 1e-3 : 1.0;
  return {*mx * f, my.value_or(*mx) * f};
}

void writeSet(Context& c, const std::string& tag, const cv::Rect2d& rect0, const std::vector<Transform>& toRef,
              const std::vector<cv::Point2d>& units) {
  const auto& t = c.input.transforms;
  for (size_t k = 0; k < t.files.size(); ++k) {
    c.progress.report(ProgressStage::ExportElastix, int(k), int(t.files.size()), tag);
    ElastixGrid grid{rect0, c.params.downsample, units[size_t(t.reference)], units[k]};
    c.folder.writeText("TransformParameters." + tag + "." + std::to_string(k) + ".txt",
                       elastixParameters(toRef[k], grid));
  }
}

}  // namespace

void writeElastix(Context& c, const std::vector<int>& rois) {
  const auto& t = c.input.transforms;
  const ElastixUnit unit = c.params.elastixUnit;
  std::vector<cv::Point2d> units;
  cv::Size refSize;
  for (size_t k = 0; k < t.files.size(); ++k) {
    c.progress.check();
    if (unit == ElastixUnit::Pixel && int(k) != t.reference) {
      units.push_back({1, 1});
      continue;
    }
    const SlidePtr s = openSlide(t.files[k]);  // header only; an unreadable slide is an IoError naming it
    units.push_back(unitOf(*s, unit));
    if (int(k) == t.reference) refSize = s->levelSize(0);
  }
  for (int r : rois)
    writeSet(c, safeName(t.rois[size_t(r)].name), cv::Rect2d(t.rois[size_t(r)].box0), t.finalToRef[size_t(r)], units);
  writeSet(c, "whole", cv::Rect2d(0, 0, refSize.width, refSize.height), t.wholeToRef, units);
}

}  // namespace exportdetail
}  // namespace wsi
