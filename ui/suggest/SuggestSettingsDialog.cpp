#include "ui/suggest/SuggestSettingsDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>

#include "core/common/Json.h"

namespace wsi::ui {

namespace {
const QString kKey = QStringLiteral("suggest/params");
constexpr int kUm = 0, kPx = 1;  // unit combo rows
}  // namespace

SuggestSettingsDialog::SuggestSettingsDialog(const SuggestParams& params, QWidget* parent)
    : QDialog(parent), m_base(params) {
  setWindowTitle(tr("Suggestion Settings"));
  auto* form = new QFormLayout(this);
  m_radius = new QDoubleSpinBox;
  m_radius->setRange(0.1, 100000);
  m_radius->setDecimals(1);
  m_unit = new QComboBox;
  m_unit->addItem(tr("µm"));
  m_unit->addItem(tr("px (level 0)"));
  auto* radiusRow = new QHBoxLayout;
  radiusRow->addWidget(m_radius, 1);
  radiusRow->addWidget(m_unit);
  auto* radiusLabel = new QLabel(tr("Smallest lumen &radius:"));
  radiusLabel->setBuddy(m_radius);  // a row of two widgets has no buddy of its own
  form->addRow(radiusLabel, radiusRow);
  m_max = new QSpinBox;
  m_max->setRange(1, 1000);
  form->addRow(tr("At &most this many:"), m_max);
  m_minScore = new QDoubleSpinBox;
  m_minScore->setRange(0, 1);
  m_minScore->setSingleStep(0.05);
  m_minScore->setDecimals(2);
  form->addRow(tr("Lowest &score shown:"), m_minScore);
  m_filled = new QCheckBox(tr("Also find lumens &full of blood by their wall"));
  m_filled->setToolTip(
      tr("Lumens full of plasma or red cells are not pale; a wall denser than the tissue "
         "encloses them"));
  form->addRow(m_filled);
  auto* buttons =
      new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults);
  buttons->button(QDialogButtonBox::RestoreDefaults)->setText(tr("Defaults"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          &SuggestSettingsDialog::restoreDefaults);
  form->addRow(buttons);
  showParams(params);
}

void SuggestSettingsDialog::showParams(const SuggestParams& p) {
  const bool um = p.minRadiusUm > 0;
  m_unit->setCurrentIndex(um ? kUm : kPx);
  m_radius->setValue(um ? p.minRadiusUm : p.minRadiusPx);
  m_max->setValue(p.maxCount);
  m_minScore->setValue(p.minScore);
  m_filled->setChecked(p.enclosedLevels > 0);
}

void SuggestSettingsDialog::restoreDefaults() { showParams(SuggestParams{}); }

SuggestParams SuggestSettingsDialog::params() const {
  SuggestParams p = m_base;
  if (m_unit->currentIndex() == kUm) p.minRadiusUm = m_radius->value();
  else p.minRadiusUm = 0, p.minRadiusPx = std::max(1.0, m_radius->value());
  p.maxCount = m_max->value();
  p.minScore = m_minScore->value();
  // On: the levels the parameters had, or the default number when they had none.
  p.enclosedLevels = !m_filled->isChecked()      ? 0
                     : m_base.enclosedLevels > 0 ? m_base.enclosedLevels
                                                 : SuggestParams{}.enclosedLevels;
  return p;
}

SuggestParams SuggestSettingsDialog::load() {
  const QString text = QSettings().value(kKey).toString();
  if (text.isEmpty()) return {};
  try {
    const SuggestParams p = paramsFromJson<SuggestParams>(Json::parse(text.toStdString()), "settings");
    return p.validate().empty() ? p : SuggestParams{};
  } catch (const std::exception&) {  // malformed settings: the defaults, not a failed suggestion
    return {};
  }
}

void SuggestSettingsDialog::store(const SuggestParams& params) {
  QSettings().setValue(kKey, QString::fromStdString(Json(params).dump()));
}

}  // namespace wsi::ui
