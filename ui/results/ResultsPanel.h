#pragma once
// Results of a registration: a Qt Charts line chart of the Dice per consecutive pair per ROI, the
// mean ± std per ROI, the time taken, and a table of per-pair statuses and flags.
#include <memory>
#include <vector>

#include <QWidget>

#include "core/register/StackRegistrar.h"

class QChart;
class QChartView;
class QLabel;
class QTableWidget;

namespace wsi::ui {

class ResultsPanel : public QWidget {
  Q_OBJECT
 public:
  // Table columns.
  enum Column { Pair, Roi, Status, Whole, Angle, Regional, Matches, Fine, Flags, ColumnCount };

  explicit ResultsPanel(QWidget* parent = nullptr);

  const std::shared_ptr<const StackRegistration>& result() const { return m_result; }
  QTableWidget* table() const { return m_table; }
  QChart* chart() const { return m_chart; }
  QString summaryText() const;  // time taken + mean ± std lines

  // Flags of one pair and ROI, as shown in the Flags column: "few matches", "fallback".
  static QStringList flags(const PairReport& pair, size_t roi);

 public slots:
  // `dicePerRoi[r][k]` = Dice(slice k, slice k+1) for ROI r (stack order); empty: no chart data.
  void setResult(std::shared_ptr<const wsi::StackRegistration> result,
                 const std::vector<std::vector<double>>& dicePerRoi = {});
  void clear();

 private:
  void fillChart(const std::vector<std::vector<double>>& dice);
  void fillTable();
  void fillSummary(const std::vector<std::vector<double>>& dice);

  std::shared_ptr<const StackRegistration> m_result;
  QLabel* m_time;
  QLabel* m_stats;
  QChart* m_chart;
  QChartView* m_chartView;
  QTableWidget* m_table;
};

}  // namespace wsi::ui
