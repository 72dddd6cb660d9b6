// app/studio/models/result_table_model.h: a query's rows (emuR's columns) as a Qt table model that
// sorts and filters itself, and their export to CSV.
#pragma once

#include <QAbstractTableModel>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "db/eql/result.h"

namespace prosodb::studio {

// Columns follow db::eql::resultColumns(). Display text is emuR's and is made only for the cells
// a view asks for; missing times are empty. Rows are the visible ones: the filter's matches in
// the sort's order, kept as indices into the result, so sorting and filtering move no strings.
// Text columns sort by their bytes (UTF-8, so by code point), number columns by value (a
// missing time or sample as -1); equal keys keep the query's order.
class ResultTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    explicit ResultTableModel(QObject* parent = nullptr);

    // Replaces the rows; the sort column and the filter stay and apply to the new rows.
    void setRows(db::eql::ResultList rows);
    const db::eql::ResultList& allRows() const { return m_rows; }
    // Whether any row is a hit of the bundle.
    bool hasBundle(schema::RowId bundleId) const;
    // Replaces the rows of one bundle with `rows`, the same query's hits of that bundle alone
    // (in the query's order), after its annotation was edited; the other rows, the sort and the
    // filter stay. When the hits are the same items (a moved boundary) they update in place and
    // the view's selection stays with them; otherwise (a split or merge) the bundle's new rows
    // take the old ones' place and the model resets. false (nothing changes) when no row is of
    // that bundle.
    bool replaceBundleRows(schema::RowId bundleId, db::eql::ResultList rows);
    // Visible row r, 0 <= r < rowCount().
    const db::eql::ResultRow& row(int r) const {
        return m_rows[m_order[static_cast<std::size_t>(r)]];
    }

    // Rows with `text` (case-insensitive) in the display text of any cell; empty: every row.
    void setFilter(const QString& text);
    const QString& filter() const { return m_filter; }
    // column -1: the query's order.
    void sort(int column, Qt::SortOrder order = Qt::AscendingOrder) override;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section,
                        Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    // One cell as text, as the table shows it and CSV writes it.
    static QString cellText(const db::eql::ResultRow& row, int column);

private:
    void rebuildOrder();
    // Runs reorder (which rebuilds m_order over unchanged m_rows indices) as a layout change
    // that keeps persistent indices on their rows.
    void relayout(const std::function<void()>& reorder);
    void sortOrder();

    db::eql::ResultList m_rows;
    std::vector<std::size_t> m_order;
    QString m_filter;
    int m_sortColumn = -1;
    Qt::SortOrder m_sortOrder = Qt::AscendingOrder;
};

// Writes the header and the given rows (in the given order) as RFC 4180 CSV: fields holding a
// comma, quote or line break are quoted, quotes doubled.
void writeResultsCsv(std::ostream& out, const db::eql::ResultList& rows);

// Writes `cells` as one CSV line quoted as writeResultsCsv quotes (the CLI's CSV quotes alike).
void writeCsvLine(std::ostream& out, const std::vector<std::string>& cells);

}  // namespace prosodb::studio
