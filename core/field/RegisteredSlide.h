#pragma once
// A section seen in the reference frame: a SlideSource whose pixels are the section resampled
// through its merged field (core/field/FieldRender.h), with the reference slide's geometry (level
// sizes, downsamples, µm per px). Lazy: a read renders only the region asked for. The main view
// browses the registered stack through it.
#include <memory>

#include "core/field/MergedField.h"
#include "core/io/SlideSource.h"

namespace wsi {

class RegisteredSlide : public SlideSource {
 public:
  RegisteredSlide(SlidePtr section, std::shared_ptr<const SectionField> field, const SlideSource& reference);

  const std::string& path() const override { return m_section->path(); }
  std::string vendor() const override { return "registered"; }
  int levelCount() const override { return int(m_levels.size()); }
  SlideLevel level(int index) const override;
  std::optional<double> mppX() const override { return m_mppX; }
  std::optional<double> mppY() const override { return m_mppY; }
  std::map<std::string, std::string> properties() const override { return m_section->properties(); }
  // The reference-frame pixels of `rect` at `level`: the section through its field, white outside it.
  cv::Mat readRegion(int level, const cv::Rect& rect) const override;

  const SlidePtr& section() const { return m_section; }
  const SectionField& field() const { return *m_field; }

 private:
  SlidePtr m_section;
  std::shared_ptr<const SectionField> m_field;
  std::vector<SlideLevel> m_levels;
  std::optional<double> m_mppX, m_mppY;
};

}  // namespace wsi
