#pragma once
// View ▸ Registered Sections: the slide a MainWindow shows for a section when it browses the
// registered stack — the section through its merged field in the reference frame
// (core/field/RegisteredSlide.h). Fields are built on first use and kept per registration.
#include <QCoreApplication>
#include <QString>
#include <map>
#include <memory>
#include <string>

#include "core/field/MergedField.h"
#include "core/io/SlideSource.h"
#include "core/register/StackRegistrar.h"

namespace wsi::ui {

class RegisteredSections {
  Q_DECLARE_TR_FUNCTIONS(RegisteredSections)

 public:
  // `slide` (the section at `path`) as the registration `reg` places it in the reference frame.
  // Returns `slide` itself, with the reason in `why`, when the section is not in `reg` or the
  // reference slide cannot be read.
  SlidePtr view(const SlidePtr& slide, const std::string& path, const std::shared_ptr<const StackRegistration>& reg,
                QString* why);
  void clear();

 private:
  std::shared_ptr<const StackRegistration> m_of;
  StackTransforms m_transforms;
  SlidePtr m_reference;
  std::map<int, std::shared_ptr<const SectionField>> m_fields;
};

}  // namespace wsi::ui
