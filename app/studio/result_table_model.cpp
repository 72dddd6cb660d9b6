// app/studio/result_table_model.cpp: cells, sort keys and CSV of query results.
#include "app/studio/result_table_model.h"

#include <ostream>

namespace prosodb::studio {

namespace {

QString optionalNumber(const std::optional<double>& v) { return v ? QString::number(*v, 'f', 3) : QString(); }
QString optionalInt(const std::optional<std::int64_t>& v) { return v ? QString::number(*v) : QString(); }

QVariant sortKey(const db::eql::ResultRow& r, int column) {
    switch (column) {
        case 1: return r.startMs ? QVariant(*r.startMs) : QVariant(-1.0);
        case 2: return r.endMs ? QVariant(*r.endMs) : QVariant(-1.0);
        case 5: return QVariant::fromValue<qlonglong>(r.startItemId);
        case 6: return QVariant::fromValue<qlonglong>(r.endItemId);
        case 9: return QVariant::fromValue<qlonglong>(r.startItemSeqIdx);
        case 10: return QVariant::fromValue<qlonglong>(r.endItemSeqIdx);
        case 12: return QVariant::fromValue<qlonglong>(r.sampleStart.value_or(-1));
        case 13: return QVariant::fromValue<qlonglong>(r.sampleEnd.value_or(-1));
        case 14: return r.sampleRate;
        default: return ResultTableModel::cellText(r, column);
    }
}

std::string csvField(const QString& text) {
    std::string s = text.toStdString();
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string quoted = "\"";
    for (char c : s) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + '"';
}

}  // namespace

ResultTableModel::ResultTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ResultTableModel::setRows(db::eql::ResultList rows) {
    beginResetModel();
    m_rows = std::move(rows);
    endResetModel();
}

int ResultTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int ResultTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(db::eql::resultColumns().size());
}

QString ResultTableModel::cellText(const db::eql::ResultRow& r, int column) {
    if (r.missing && column != 3 && column != 4 && column != 14) return {};
    switch (column) {
        case 0: return QString::fromStdString(r.labels);
        case 1: return optionalNumber(r.startMs);
        case 2: return optionalNumber(r.endMs);
        case 3: return QString::fromStdString(r.session);
        case 4: return QString::fromStdString(r.bundle);
        case 5: return QString::number(r.startItemId);
        case 6: return QString::number(r.endItemId);
        case 7: return QString::fromStdString(r.level);
        case 8: return QString::fromStdString(r.attribute);
        case 9: return QString::number(r.startItemSeqIdx);
        case 10: return QString::number(r.endItemSeqIdx);
        case 11: return QString::fromStdString(r.type);
        case 12: return optionalInt(r.sampleStart);
        case 13: return optionalInt(r.sampleEnd);
        case 14: return QString::number(r.sampleRate, 'g', 10);
        default: return {};
    }
}

QVariant ResultTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const db::eql::ResultRow& r = row(index.row());
    if (role == Qt::DisplayRole) return cellText(r, index.column());
    if (role == kSortRole) return sortKey(r, index.column());
    if (role == Qt::TextAlignmentRole) {
        const int c = index.column();
        const bool numeric = c == 1 || c == 2 || c == 5 || c == 6 || c == 9 || c == 10 || c >= 12;
        return QVariant::fromValue(numeric ? Qt::AlignRight | Qt::AlignVCenter : Qt::AlignLeft | Qt::AlignVCenter);
    }
    return {};
}

QVariant ResultTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole) return {};
    if (orientation == Qt::Vertical) return section + 1;
    const auto& columns = db::eql::resultColumns();
    if (section < 0 || section >= static_cast<int>(columns.size())) return {};
    return QString::fromStdString(columns[static_cast<std::size_t>(section)]);
}

void writeResultsCsv(std::ostream& out, const db::eql::ResultList& rows) {
    const auto& columns = db::eql::resultColumns();
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << '\n';
    for (const db::eql::ResultRow& r : rows) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
            out << (c ? "," : "") << csvField(ResultTableModel::cellText(r, static_cast<int>(c)));
        }
        out << '\n';
    }
}

}  // namespace prosodb::studio
