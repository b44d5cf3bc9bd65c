#pragma once
// Edit ▸ Suggestion Settings…: what Suggest Vessels looks for — the smallest lumen radius (µm, or
// level-0 px for slides that do not say their µm/px), how many suggestions at most, the lowest
// score shown, and whether lumens full of plasma or red cells are sought by their wall. The other
// SuggestParams keep their values. Remembered in QSettings (`suggest/params`, SuggestParams' JSON).
#include <QDialog>

#include "core/vessel/VesselSuggest.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace wsi::ui {

class SuggestSettingsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit SuggestSettingsDialog(const SuggestParams& params, QWidget* parent = nullptr);
  SuggestParams params() const;  // the edited parameters
  void restoreDefaults();

  // The remembered parameters (defaults when none are stored or the stored ones are malformed).
  static SuggestParams load();
  static void store(const SuggestParams& params);

 private:
  void showParams(const SuggestParams& p);

  SuggestParams m_base;  // the keys the dialog does not show pass through
  QDoubleSpinBox* m_radius;
  QComboBox* m_unit;
  QSpinBox* m_max;
  QDoubleSpinBox* m_minScore;
  QCheckBox* m_filled;
};

}  // namespace wsi::ui
