#include "core/field/RegisteredSlide.h"

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/field/FieldRender.h"
#include "core/register/WarpedRegion.h"

namespace wsi {

RegisteredSlide::RegisteredSlide(SlidePtr section, std::shared_ptr<const SectionField> field,
                                 const SlideSource& reference)
    : m_section(std::move(section)), m_field(std::move(field)), m_mppX(reference.mppX()), m_mppY(reference.mppY()) {
  if (!m_section || !m_field) throw UsageError("registered slide", "needs a section and its field");
  for (int i = 0; i < reference.levelCount(); ++i) m_levels.push_back(reference.level(i));
}

SlideLevel RegisteredSlide::level(int index) const {
  if (index < 0 || index >= levelCount())
    throw UsageError(path(),
                     "no level " + std::to_string(index) + " (the slide has " + std::to_string(levelCount()) + ")");
  return m_levels[size_t(index)];
}

cv::Mat RegisteredSlide::readRegion(int lvl, const cv::Rect& rect) const {
  const double ds = level(lvl).downsample;
  if (rect.width <= 0 || rect.height <= 0 || rect.width > 16384 || rect.height > 16384)
    throw UsageError(path(), "read of " + std::to_string(rect.width) + "x" + std::to_string(rect.height) +
                                 " px refused (at most 16384 on a side)");
  const cv::Rect2d r0(rect.x * ds, rect.y * ds, rect.width * ds, rect.height * ds);
  cv::Mat out = m_field->pulls().empty() ? renderWarped(*m_section, m_field->wholeToRef(), ds, r0)
                                         : renderThroughField(*m_section, *m_field, ds, r0);
  if (out.size() != rect.size()) cv::resize(out, out, rect.size(), 0, 0, cv::INTER_NEAREST);  // rounding of ds·w
  return out;
}

}  // namespace wsi
