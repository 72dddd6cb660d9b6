// app/studio/result_table_model.h: a query's rows (emuR's columns) as a Qt table model, and
// their export to CSV.
#pragma once

#include <QAbstractTableModel>

#include <iosfwd>

#include "db/eql/result.h"

namespace prosodb::studio {

// Columns follow db::eql::resultColumns(). Display text is emuR's; Qt::UserRole gives the sort
// key (numbers as numbers, so "start" sorts by time, not as text). Missing times are empty.
class ResultTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kSortRole = Qt::UserRole;

    explicit ResultTableModel(QObject* parent = nullptr);

    void setRows(db::eql::ResultList rows);
    const db::eql::ResultList& rows() const { return m_rows; }
    const db::eql::ResultRow& row(int r) const { return m_rows[static_cast<std::size_t>(r)]; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // One cell as text, as the table shows it and CSV writes it.
    static QString cellText(const db::eql::ResultRow& row, int column);

private:
    db::eql::ResultList m_rows;
};

// Writes the header and the given rows (in the given order) as RFC 4180 CSV: fields holding a
// comma, quote or line break are quoted, quotes doubled.
void writeResultsCsv(std::ostream& out, const db::eql::ResultList& rows);

}  // namespace prosodb::studio
