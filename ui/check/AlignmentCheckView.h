#pragma once
// The alignment check: flip through a registered ROI (every section warped into the reference
// frame, rendered off the GUI thread) or the whole registered stack at low magnification, compare
// each section with the previous one (side by side, blend, checkerboard, difference, flicker),
// see the lumen-mask outlines (previous section blue, this one green) and the pair's flags, and
// edit the masks with a brush and an eraser (undo/redo). Knows nothing of MainWindow: the
// registration and masks come in through setters, edited masks go out through the editor's sink.
// Sections are rendered only while the view is visible.
#include <QWidget>
#include <memory>
#include <vector>

#include "core/lumen/RegisteredMasks.h"
#include "core/register/StackRegistrar.h"
#include "ui/check/CheckCompose.h"
#include "ui/check/CheckFrame.h"
#include "ui/session/SessionTypes.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace wsi::ui {

class CheckCanvas;
class ContourCache;
class MaskEditor;
class SectionRenderer;

class AlignmentCheckView : public QWidget {
  Q_OBJECT
 public:
  explicit AlignmentCheckView(QWidget* parent = nullptr);
  ~AlignmentCheckView() override;

  void setRegistration(std::shared_ptr<const StackRegistration> registration);
  void setMasks(std::vector<RegisteredMasks> masks);  // from elsewhere: resets the undo history
  // A banner above the image (the result is out of date); empty hides it.
  void setStaleText(const QString& text);
  QString staleText() const;
  // Extra per-pair flags (the lumen Dice drops), listed with the engine's.
  void setDiceSeries(std::vector<DiceSeries> series);

  void setRoi(int roi);  // index into the registration's ROIs; -1 = the whole stack
  int roi() const { return m_roi; }
  void setSection(int section);
  int section() const { return m_section; }
  int sections() const;
  void setMode(CheckMode mode);
  CheckMode mode() const { return m_mode; }
  void setBlend(double weight);  // of the current section, 0..1
  void setTileSize(int px);
  void setResolution(double downsample);  // ROI frames; 0 = fit into 2048 px
  void setEditing(bool on);
  void setEraser(bool on);
  void setBrushRadius(int imagePx);
  void undo();
  void redo();

  // Both images of the pair on screen are rendered (or failed) and the outlines are computed.
  bool settled() const;
  const CheckFrame* frame() const { return m_frame.get(); }
  CheckCanvas* canvas() const { return m_canvas; }
  SectionRenderer* renderer() const { return m_renderer; }
  MaskEditor* editor() const { return m_editor; }
  QListWidget* flagList() const { return m_flagList; }
  QLabel* pairFlagsLabel() const { return m_pairFlags; }

 Q_SIGNALS:
  void sectionChanged(int section);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void hideEvent(QHideEvent* e) override;

 private:
  void buildControls();
  QWidget* buildNavigationRow();
  QWidget* buildEditRow();
  void connectControls();
  void routeKeysToCanvas();
  void rebuildFrame();
  void refresh();
  void requestRenders();
  void fillContours(CheckContent& c, const RoiSpec& roi) const;
  void updateLabels();
  void fillFlagList();
  void onStroke(QPointF imagePx, bool erase, bool start);
  void detach();
  const RoiSpec* currentRoi() const;

  std::shared_ptr<const StackRegistration> m_registration;
  std::shared_ptr<const CheckFrame> m_frame;
  int m_roi = 0, m_section = 0, m_generation = 0;
  int m_wholeItem = -1;  // the whole stack as last chosen: -1 merged field, -2 whole-tissue transform
  CheckMode m_mode = CheckMode::SideBySide;
  double m_blend = 0.5, m_resolution = 0;
  int m_tile = 64, m_radius = 12;
  bool m_eraser = false, m_flickerCurrent = true, m_wantWhole = false;

  SectionRenderer* m_renderer;
  MaskEditor* m_editor;
  ContourCache* m_contours;
  CheckCanvas* m_canvas = nullptr;
  QTimer* m_flicker = nullptr;
  QComboBox* m_roiBox = nullptr;
  QComboBox* m_modeBox = nullptr;
  QComboBox* m_resolutionBox = nullptr;
  QToolButton *m_prev = nullptr, *m_next = nullptr, *m_fit = nullptr, *m_detach = nullptr;
  QToolButton *m_edit = nullptr, *m_erase = nullptr, *m_undo = nullptr, *m_redo = nullptr;
  QSlider* m_blendSlider = nullptr;
  QSpinBox* m_tileSpin = nullptr;
  QSpinBox* m_radiusSpin = nullptr;
  QLabel *m_sectionLabel = nullptr, *m_pairFlags = nullptr, *m_status = nullptr, *m_zoomLabel = nullptr;
  QLabel* m_stale = nullptr;
  std::vector<DiceSeries> m_dice;
  QListWidget* m_flagList = nullptr;
};

}  // namespace wsi::ui
