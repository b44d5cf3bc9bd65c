#pragma once
// The vessel suggestions over the slide view: each candidate's box dashed, labelled with its rank
// and score, with two buttons at its top-right corner — ✓ accepts it (accepted(index)), ✕ dismisses
// it (dismissed(index)). Drawn only while the slice the suggestions were made on is shown.
#include <QObject>
#include <QRectF>
#include <vector>

#include "core/vessel/VesselSuggest.h"
#include "ui/view/ViewOverlay.h"

namespace wsi::ui {

class SuggestionOverlay : public QObject, public ViewOverlay {
  Q_OBJECT
 public:
  explicit SuggestionOverlay(QObject* parent = nullptr);

  void setSuggestions(std::vector<VesselSuggestion> suggestions);
  const std::vector<VesselSuggestion>& suggestions() const { return m_suggestions; }
  void remove(int index);
  void setShown(bool shown);  // false while another slice is shown
  bool isShown() const { return m_shown; }

  // Widget rectangles of suggestion `index`'s buttons (for tests and hit testing).
  QRectF acceptButton(int index, const SlideView& view) const;
  QRectF dismissButton(int index, const SlideView& view) const;

  void paintOverlay(QPainter& painter, const SlideView& view) override;
  bool mousePress(QMouseEvent* e, SlideView& view) override;

 Q_SIGNALS:
  void accepted(int index);
  void dismissed(int index);
  void changed();  // the suggestions shown changed (also to none)

 private:
  QRectF buttonRect(int index, const SlideView& view, int slot) const;

  std::vector<VesselSuggestion> m_suggestions;
  bool m_shown = true;
};

}  // namespace wsi::ui
