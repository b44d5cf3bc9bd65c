#pragma once
// What an export writes and how: the kinds (a registered stack, transforms, masks, Dice), the image
// format and the sampling. Plain struct with JSON round trip and validate(), like every Params.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/field/MergedField.h"

namespace wsi {

// GeoJson: per section, the ROI boxes and lumen outlines on that section's slide (QuPath).
// Field: per section, the merged field as a displacement image and an elastix transform.
enum class ExportKind { RoiStack, WholeStack, Transforms, Elastix, Masks, Dice, GeoJson, Field };
// What carries a whole section into the reference frame (core/field/MergedField.h).
enum class SectionMapping { Merged, WholeTissue };
// ImageJ: multi-page TIFF with ImageJ's description (Fiji opens it as a stack with the spacing);
// OmeTiff: the OME-XML in the first page's description, one plane (IFD) per section.
enum class StackFormat { ImageJTiff, OmeTiff };
// Physical unit of the elastix TransformParameters files: level-0 px of each slide, µm or mm
// (ITK reads a TIFF's resolution tags as mm).
enum class ElastixUnit { Pixel, Micrometre, Millimetre };

template <>
struct EnumNames<ExportKind> {
  static constexpr std::pair<ExportKind, std::string_view> names[] = {
      {ExportKind::RoiStack, "roi-stack"},    {ExportKind::WholeStack, "whole-stack"},
      {ExportKind::Transforms, "transforms"}, {ExportKind::Elastix, "elastix"},
      {ExportKind::Masks, "masks"},           {ExportKind::Dice, "dice"},
      {ExportKind::GeoJson, "geojson"},       {ExportKind::Field, "field"}};
};
template <>
struct EnumNames<SectionMapping> {
  static constexpr std::pair<SectionMapping, std::string_view> names[] = {
      {SectionMapping::Merged, "merged"}, {SectionMapping::WholeTissue, "whole-tissue"}};
};
template <>
struct EnumNames<StackFormat> {
  static constexpr std::pair<StackFormat, std::string_view> names[] = {{StackFormat::ImageJTiff, "tiff"},
                                                                       {StackFormat::OmeTiff, "ome-tiff"}};
};
template <>
struct EnumNames<ElastixUnit> {
  static constexpr std::pair<ElastixUnit, std::string_view> names[] = {
      {ElastixUnit::Pixel, "px"}, {ElastixUnit::Micrometre, "um"}, {ElastixUnit::Millimetre, "mm"}};
};

struct ExportParams {
  ExportKind kind = ExportKind::RoiStack;
  StackFormat format = StackFormat::ImageJTiff;
  std::string roi;                // ROI name; empty = the first ROI (every ROI for transforms/elastix)
  double downsample = 1;          // level-0 px per output px (1 = level 0)
  double sectionThicknessUm = 4;  // z spacing of the stacks
  bool deflate = false;           // Deflate-compressed pages (Fiji and Bio-Formats read them)
  ElastixUnit elastixUnit = ElastixUnit::Pixel;
  bool force = false;         // write into a folder that already has files
  double bandMegabytes = 32;  // pixels rendered at once (a page is written in row bands)
  int blockColumns = 1024;    // a band is rendered in blocks this wide (bounds a rotated source read)
  SectionMapping field = SectionMapping::Merged;  // whole-stack: the merged field or the whole-tissue matrix
  FieldParams fieldParams;
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(ExportParams, kind, format, roi, downsample, sectionThicknessUm,
                                                deflate, elastixUnit, force, bandMegabytes, blockColumns, field,
                                                fieldParams)

}  // namespace wsi
