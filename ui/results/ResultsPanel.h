#pragma once
// Results of a registration: a banner when the result is out of date, the time taken, a Qt Charts
// line chart of every Dice series (per ROI and source: segmented, imported, drawn, generator truth)
// in the ROI's colour with the drops marked, the mean ± std per series, and a table of per-pair
// statuses, per-level agreement, Dice and flags. With a session it follows the session's result,
// Dice and staleness; without one (tests) it shows what setResult() / showResult() are given.
#include <memory>
#include <vector>

#include <QWidget>

#include "core/register/StackRegistrar.h"
#include "ui/session/SessionTypes.h"

class QChart;
class QChartView;
class QLabel;
class QTableWidget;

namespace wsi::ui {

class Session;

class ResultsPanel : public QWidget {
  Q_OBJECT
 public:
  // Table columns.
  enum Column { Pair, Roi, Status, Whole, Angle, Regional, Agreement, Fine, Residual, Dice, Flags, ColumnCount };

  explicit ResultsPanel(QWidget* parent = nullptr);

  void setSession(Session* session);
  const std::shared_ptr<const StackRegistration>& result() const { return m_result; }
  const std::vector<DiceSeries>& dice() const { return m_dice; }
  QTableWidget* table() const { return m_table; }
  QChart* chart() const { return m_chart; }
  QString summaryText() const;  // time taken + mean ± std lines
  QString staleText() const;    // the banner's text, empty when the result is current

  // The flag names of one pair and ROI as shown in the Flags column ("few matches", "Dice drop").
  QStringList flags(const PairReport& pair, size_t roi) const;

 public Q_SLOTS:
  // `dicePerRoi[r][k]` = Dice(slice k, slice k+1) of ROI r from the generator's truth (what the
  // registration worker computes for a generated stack); empty: no chart data.
  void setResult(std::shared_ptr<const wsi::StackRegistration> result,
                 const std::vector<std::vector<double>>& dicePerRoi = {});
  void showResult(std::shared_ptr<const wsi::StackRegistration> result, std::vector<DiceSeries> dice,
                  const QString& staleText = {});
  void clear();

 private:
  void fromSession();
  void fillTable();
  void fillSummary();
  QColor colourOf(const std::string& roi, size_t index) const;
  QString diceText(const std::string& roi, int pair) const;
  QString residualText(const PairReport& pair, size_t roi) const;  // empty without the stack-level solution

  Session* m_session = nullptr;
  std::shared_ptr<const StackRegistration> m_result;
  std::vector<DiceSeries> m_dice;
  QLabel* m_stale;
  QLabel* m_time;
  QLabel* m_stats;
  QChart* m_chart;
  QChartView* m_chartView;
  QTableWidget* m_table;
};

}  // namespace wsi::ui
