// app/studio/panels/results_panel.h: the results table: sortable, filterable, exportable to CSV;
// activating a row asks for its segment in the signal view.
#pragma once

#include <QWidget>

#include "db/eql/result.h"

class QLabel;
class QLineEdit;
class QTableView;

namespace prosodb::studio {

class ResultTableModel;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(QWidget* parent = nullptr);

    // Shows the rows with how long the query took (ms; negative: not shown) and the query that
    // gave them (empty: none), so that an edited bundle's rows can be asked again.
    void setResults(db::eql::ResultList rows, double elapsedMs = -1, const QString& eql = {});
    // The query whose rows are shown, as setResults was given it.
    const QString& query() const { return m_query; }
    // Replaces the shown rows of one bundle with `rows`, the query's hits of that bundle after
    // an edit (ResultTableModel::replaceBundleRows); false when none of the rows is of it.
    bool updateBundle(schema::RowId bundleId, db::eql::ResultList rows);
    // Rows as the table shows them now (sorted, filtered).
    int visibleRows() const;
    const db::eql::ResultRow& visibleRow(int row) const;
    // The filter: rows whose cells contain `text` (case-insensitive) in any column.
    void setFilter(const QString& text);
    // Writes the visible rows, in their order, to `file`; false (with the reason in `error`)
    // when the file cannot be written.
    bool exportCsv(const QString& file, QString* error = nullptr) const;
    void sortByColumn(int column, Qt::SortOrder order);
    // Selects the visible row and emits rowActivated for it.
    void activate(int visibleRow);

    ResultTableModel* model() const { return m_model; }
    QTableView* view() const { return m_view; }

signals:
    void rowActivated(const prosodb::db::eql::ResultRow& row);

private:
    void exportWithDialog();
    void updateSummary();

    ResultTableModel* m_model;
    QTableView* m_view;
    QLineEdit* m_filter;
    QLabel* m_summary;
    double m_elapsedMs = -1;
    QString m_query;
};

}  // namespace prosodb::studio
