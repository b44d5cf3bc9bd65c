#pragma once
// The registration parameters dialog, generated from RegistrationParams' JSON (see JsonForm).
// OK validates through paramsFromJson<RegistrationParams> / validate(): problems are listed in the
// dialog, the bad editors are framed red, and the dialog stays open. The reference slice is not
// shown (the main window chooses it); it passes through unchanged.
#include <QDialog>

#include "core/register/StackRegistrar.h"

class QLabel;

namespace wsi::ui {

class JsonForm;

class ParamsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ParamsDialog(const RegistrationParams& params, QWidget* parent = nullptr);

  // The accepted parameters (the ones given until OK succeeded).
  const RegistrationParams& params() const { return m_params; }
  JsonForm* form() const { return m_form; }
  // The problems shown after the last refused OK (empty when none).
  QString problemsText() const;

  // Allowed values of the string parameters, found by asking validate() about an impossible value.
  static std::map<std::string, QStringList> stringChoices();

 public Q_SLOTS:
  void accept() override;
  void restoreDefaults();

 private:
  RegistrationParams m_params;
  JsonForm* m_form;
  QLabel* m_problems;
};

}  // namespace wsi::ui
