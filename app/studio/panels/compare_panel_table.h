// app/studio/panels/compare_panel_table.h: the compare view's statistics table: per measure and
// pair of groups, each group's n, mean and sd, then Welch's t, df and p and Cohen's d, as a Qt
// model and as CSV.
#pragma once

#include <QAbstractTableModel>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/analysis/group_comparison.h"

namespace prosodb::studio {

// One row per measure and pair of groups (a < b, in the comparison's order): with two groups, a
// row per measure. Display text rounds (means and sds to 4 significant digits, t and d to 3
// decimals, df to 1, p to 4 significant digits, "NA" where there is no number); kValueRole gives
// the comparison's own number as a double (NaN where none; n as a count) or, in the text columns,
// the text. A test whose status is not ok says why in its tool tip.
class ComparisonTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kValueRole = Qt::UserRole;
    enum Column {
        kMeasure,
        kUnit,
        kGroupA,
        kNA,
        kMeanA,
        kSdA,
        kGroupB,
        kNB,
        kMeanB,
        kSdB,
        kT,
        kDf,
        kP,
        kD,
        kColumns
    };

    explicit ComparisonTableModel(QObject* parent = nullptr);

    void setComparison(analysis::Comparison comparison);
    const analysis::Comparison& comparison() const { return m_comparison; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section,
                        Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    struct Row {
        std::size_t measure = 0;
        std::size_t pair = 0;
    };
    analysis::Comparison m_comparison;
    std::vector<Row> m_rows;
};

// The CSV header: measure, unit, group_a, n_a, mean_a, sd_a, group_b, n_b, mean_b, sd_b, t, df,
// p, cohens_d, status (ok, too few samples, zero variance).
const std::vector<std::string>& comparisonTableColumns();

// Writes the header and a line per row of the table (the same rows, in the same order) as CSV,
// numbers in full (the shortest text that reads back as the same double; NA, Inf, -Inf).
void writeComparisonTableCsv(std::ostream& out, const analysis::Comparison& comparison);

}  // namespace prosodb::studio
