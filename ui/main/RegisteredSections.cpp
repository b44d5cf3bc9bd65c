#include "ui/main/RegisteredSections.h"

#include <exception>

#include "core/field/RegisteredSlide.h"
#include "core/io/SlideFactory.h"
#include "core/register/RegistrationIo.h"

namespace wsi::ui {

void RegisteredSections::clear() {
  m_of.reset();
  m_reference.reset();
  m_fields.clear();
}

SlidePtr RegisteredSections::view(const SlidePtr& slide, const std::string& path,
                                  const std::shared_ptr<const StackRegistration>& reg, QString* why) {
  if (!slide) return slide;
  if (!reg) {
    if (why) *why = tr("no registration yet");
    return slide;
  }
  if (reg != m_of) {
    clear();
    m_of = reg;
    m_transforms = storedTransforms(*reg);
  }
  int k = -1;
  for (size_t i = 0; i < reg->files.size(); ++i)
    if (reg->files[i] == path) k = int(i);
  if (k < 0) {
    if (why) *why = tr("this slice is not in the registration");
    return slide;
  }
  try {
    if (!m_reference) m_reference = openSlide(reg->files.at(size_t(reg->reference)));
    auto& field = m_fields[k];
    if (!field) {
      const cv::Size s0 = m_reference->levelSize(0);
      field = std::make_shared<const SectionField>(mergedField(m_transforms, k, s0, FieldParams{}));
    }
    return std::make_shared<const RegisteredSlide>(slide, field, *m_reference);
  } catch (const std::exception& e) {
    if (why) *why = QString::fromLocal8Bit(e.what());
    return slide;
  }
}

}  // namespace wsi::ui
