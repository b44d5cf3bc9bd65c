#include "ui/register/ParamsDialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "core/common/Error.h"
#include "ui/register/JsonForm.h"

namespace wsi::ui {
namespace {

// Every string leaf of `j` as a dotted path.
void stringPaths(const Json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) stringPaths(*it, path, out);
    else if (it->is_string()) out.push_back(path);
  }
}

Json::json_pointer pointer(const std::string& path) {
  std::string p = "/" + path;
  std::replace(p.begin(), p.end(), '.', '/');
  return Json::json_pointer(p);
}

// "regional.levels: must be …" → "regional.levels".
std::string problemPath(const std::string& problem) { return problem.substr(0, problem.find(':')); }

JsonForm::Options formOptions() {
  JsonForm::Options o;
  o.choices = ParamsDialog::stringChoices();
  o.hidden = {"reference"};
  // Pipeline order for the sections; the most used settings first inside them.
  o.first = {// the sections, in pipeline order
             "regionalEnabled", "wholeTissue", "regional", "fine", "tissueCheck",
             // the most used settings
             "fine.enabled", "regional.levels", "regional.fit", "regional.cost", "wholeTissue.analysisMaxSide"};
  return o;
}

}  // namespace

std::map<std::string, QStringList> ParamsDialog::stringChoices() {
  const Json defaults = RegistrationParams{};
  std::vector<std::string> paths;
  stringPaths(defaults, "", paths);
  std::map<std::string, QStringList> out;
  for (const auto& path : paths) {
    // A named enum refuses a name it does not have and says which it has (core/common/EnumNames.h).
    Json probe = defaults;
    probe[pointer(path)] = "\x01";
    try {
      (void)probe.get<RegistrationParams>();
    } catch (const UnknownName& e) {
      QStringList choices;
      for (const auto& n : e.names()) choices << QString::fromStdString(n);
      out[path] = choices;
    }
  }
  return out;
}

ParamsDialog::ParamsDialog(const RegistrationParams& params, QWidget* parent)
    : QDialog(parent), m_params(params), m_form(new JsonForm(Json(RegistrationParams{}), formOptions())),
      m_problems(new QLabel) {
  setWindowTitle(tr("Registration parameters"));
  m_form->setValue(Json(params));
  auto* scroll = new QScrollArea;
  scroll->setWidget(m_form);
  scroll->setWidgetResizable(true);
  m_problems->setObjectName(QStringLiteral("problems"));
  m_problems->setWordWrap(true);
  m_problems->setStyleSheet(QStringLiteral("color: #b00000;"));
  m_problems->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_problems->hide();
  auto* buttons =
      new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults);
  buttons->button(QDialogButtonBox::RestoreDefaults)->setText(tr("Defaults"));
  connect(buttons, &QDialogButtonBox::accepted, this, &ParamsDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &ParamsDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          &ParamsDialog::restoreDefaults);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(scroll, 1);
  layout->addWidget(m_problems);
  layout->addWidget(buttons);
  resize(560, 720);
}

void ParamsDialog::restoreDefaults() {
  RegistrationParams defaults;
  defaults.reference = m_form->value().value("reference", 0);  // the stack's, not a parameter to reset
  m_form->setValue(Json(defaults));
  m_form->markInvalid({});
  m_problems->hide();
}

QString ParamsDialog::problemsText() const { return m_problems->isVisible() ? m_problems->text() : QString(); }

void ParamsDialog::accept() {
  const Json j = m_form->value();
  RegistrationParams read;
  const std::vector<std::string> problems = readParams(j, read);
  if (problems.empty()) {
    m_params = read;
    m_form->markInvalid({});
    m_problems->hide();
    QDialog::accept();
    return;
  }
  std::vector<std::string> paths;
  QString text = tr("Please correct these parameters:");
  for (const auto& p : problems) {
    paths.push_back(problemPath(p));
    text += QStringLiteral("\n• ") + QString::fromStdString(p);
  }
  m_form->markInvalid(paths);
  m_problems->setText(text);
  m_problems->show();
}

}  // namespace wsi::ui
