#include "core/export/DiceCsv.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/export/ExportSteps.h"
#include "core/metrics/Dice.h"

namespace wsi {
namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

}  // namespace

std::string diceCsv(const std::vector<const RegisteredMasks*>& masks) {
  std::ostringstream s;
  s << "roi,section_a,section_b,dice\n";
  for (const RegisteredMasks* m : masks) {
    std::vector<double> values;
    for (size_t k = 0; k + 1 < m->sections.size(); ++k) {
      const cv::Mat& a = m->sections[k];
      const cv::Mat& b = m->sections[k + 1];
      const double d = (a.empty() || b.empty() || a.size() != b.size()) ? NAN : dice(a, b);
      values.push_back(d);
      s << csvField(m->roiName) << ',' << k + 1 << ',' << k + 2 << ',' << number(d) << '\n';
    }
    const MeanStd ms = meanStd(values);
    s << csvField(m->roiName) << ",mean,," << number(ms.count > 0 ? ms.mean : NAN) << '\n';
  }
  return s.str();
}

namespace exportdetail {

void writeDiceCsv(Context& c, const std::vector<const RegisteredMasks*>& masks) {
  c.progress.report("export dice", 0, 1);
  const std::string name = masks.size() == 1 ? "dice-" + safeName(masks[0]->roiName) + ".csv" : "dice.csv";
  c.folder.writeText(name, diceCsv(masks));
  c.progress.report("export dice", 1, 1);
}

}  // namespace exportdetail
}  // namespace wsi
