#pragma once
// The export steps behind runExport (Export.cpp), one per kind. Internal to core/export.
#include "core/export/Export.h"
#include "core/export/OutputFolder.h"

namespace wsi::exportdetail {

struct Context {
  const ExportInput& input;
  const ExportParams& params;
  OutputFolder& folder;
  Progress& progress;
  ExportResult& result;
};

void writeRoiStack(Context& c, int roi);
void writeWholeStack(Context& c);
void writeMaskStack(Context& c, const RegisteredMasks& masks);
void writeDiceCsv(Context& c, const std::vector<const RegisteredMasks*>& masks);
void writeElastix(Context& c, const std::vector<int>& rois);
// Per section: field-<k>.mhd/.raw (displacement image), TransformParameters.field.<k>.txt, and field.json.
void writeFieldFiles(Context& c);
// One <slide stem>.geojson per section: the ROI boxes of `rois` and the outlines of `masks` (may be empty).
void writeGeoJsonFiles(Context& c, const std::vector<int>& rois, const std::vector<const RegisteredMasks*>& masks);

// "<base>.tif" or "<base>.ome.tif" for the chosen format.
std::string stackFileName(const std::string& base, const ExportParams& p);
// A file-name-safe version of a ROI name.
std::string safeName(const std::string& name);

}  // namespace wsi::exportdetail
