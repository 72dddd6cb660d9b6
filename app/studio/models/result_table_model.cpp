// app/studio/models/result_table_model.cpp: cells, sorting and filtering on indices, and CSV of
// query results.
#include "app/studio/models/result_table_model.h"

#include <algorithm>
#include <functional>
#include <iterator>
#include <numeric>
#include <ostream>
#include <string_view>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>

namespace prosodb::studio {

namespace {

using db::eql::ResultRow;

QString optionalNumber(const std::optional<double>& v) {
    return v ? QString::number(*v, 'f', 3) : QString();
}
QString optionalInt(const std::optional<std::int64_t>& v) {
    return v ? QString::number(*v) : QString();
}

// A missing row (no hit in its bundle) shows only its session, bundle and sample rate, and
// sorts by what it shows: empty text, -1 for numbers.
bool hidden(const ResultRow& r, int column) {
    return r.missing && column != 3 && column != 4 && column != 14;
}

bool isTextColumn(int column) {
    return column == 0 || column == 3 || column == 4 || column == 7 || column == 8 || column == 11;
}

// The string a text column sorts by.
const std::string& textKey(const ResultRow& r, int column) {
    static const std::string kEmpty;
    if (hidden(r, column)) return kEmpty;
    switch (column) {
        case 0:
            return r.labels;
        case 3:
            return r.session;
        case 4:
            return r.bundle;
        case 7:
            return r.level;
        case 8:
            return r.attribute;
        case 11:
            return r.type;
        default:
            return kEmpty;
    }
}

double numberKey(const ResultRow& r, int column) {
    if (hidden(r, column)) return -1.0;
    switch (column) {
        case 1:
            return r.startMs.value_or(-1.0);
        case 2:
            return r.endMs.value_or(-1.0);
        case 5:
            return static_cast<double>(r.startItemId);
        case 6:
            return static_cast<double>(r.endItemId);
        case 9:
            return static_cast<double>(r.startItemSeqIdx);
        case 10:
            return static_cast<double>(r.endItemSeqIdx);
        case 12:
            return static_cast<double>(r.sampleStart.value_or(-1));
        case 13:
            return static_cast<double>(r.sampleEnd.value_or(-1));
        case 14:
            return r.sampleRate;
        default:
            return 0.0;
    }
}

char asciiLower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

// Case-insensitive search of one text in a row's cells that makes no QString per cell: string
// fields are searched in place, numbers are formatted only when the text could be part of one.
// Text with non-ASCII letters falls back to QString's Unicode case folding.
class CellMatcher {
public:
    explicit CellMatcher(const QString& text)
        : m_text(text), m_folded(text.toLower().toStdString()) {
        for (const QChar c : text) m_ascii &= c.unicode() < 0x80;
        m_numeric = std::all_of(m_folded.begin(), m_folded.end(), [](char c) {
            return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e';
        });
    }

    bool matches(const ResultRow& r) const {
        if (!m_ascii) {
            for (int c = 0; c < static_cast<int>(db::eql::resultColumns().size()); ++c)
                if (ResultTableModel::cellText(r, c).contains(m_text, Qt::CaseInsensitive))
                    return true;
            return false;
        }
        if (contains(r.session) || contains(r.bundle)) return true;
        if (!r.missing &&
            (contains(r.labels) || contains(r.level) || contains(r.attribute) || contains(r.type)))
            return true;
        return m_numeric && numberMatches(r);
    }

private:
    bool contains(std::string_view haystack) const {
        return std::search(haystack.begin(), haystack.end(), m_folded.begin(), m_folded.end(),
                           [](char h, char n) { return asciiLower(h) == n; }) != haystack.end();
    }

    bool numberMatches(const ResultRow& r) const {
        if (sampleRateText(r.sampleRate).find(m_folded) != std::string::npos) return true;
        if (r.missing) return false;
        fmt::memory_buffer b;
        const auto sep = [&b] { b.push_back('|'); };
        if (r.startMs) fmt::format_to(std::back_inserter(b), "{:.3f}", *r.startMs);
        sep();
        if (r.endMs) fmt::format_to(std::back_inserter(b), "{:.3f}", *r.endMs);
        sep();
        fmt::format_to(std::back_inserter(b), "{}|{}|{}|{}|", r.startItemId, r.endItemId,
                       r.startItemSeqIdx, r.endItemSeqIdx);
        if (r.sampleStart) fmt::format_to(std::back_inserter(b), "{}", *r.sampleStart);
        sep();
        if (r.sampleEnd) fmt::format_to(std::back_inserter(b), "{}", *r.sampleEnd);
        return contains(std::string_view(b.data(), b.size()));
    }

    // Qt's 'g' formatting, made once per distinct rate (a result has one or a few).
    const std::string& sampleRateText(double rate) const {
        if (rate != m_rate || m_rateText.empty()) {
            m_rate = rate;
            m_rateText = QString::number(rate, 'g', 10).toLower().toStdString();
        }
        return m_rateText;
    }

    QString m_text;
    std::string m_folded;
    bool m_ascii = true;
    bool m_numeric = false;
    mutable double m_rate = 0.0;
    mutable std::string m_rateText;
};

std::string csvField(const std::string& s) {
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
    rebuildOrder();
    endResetModel();
}

void ResultTableModel::setFilter(const QString& text) {
    if (text == m_filter) return;
    beginResetModel();
    m_filter = text;
    rebuildOrder();
    endResetModel();
}

void ResultTableModel::rebuildOrder() {
    m_order.clear();
    m_order.reserve(m_rows.size());
    if (m_filter.isEmpty()) {
        m_order.resize(m_rows.size());
        std::iota(m_order.begin(), m_order.end(), std::size_t{0});
    } else {
        const CellMatcher matcher(m_filter);
        for (std::size_t i = 0; i < m_rows.size(); ++i)
            if (matcher.matches(m_rows[i])) m_order.push_back(i);
    }
    if (m_sortColumn >= 0) sortOrder();
}

void ResultTableModel::sortOrder() {
    std::sort(m_order.begin(), m_order.end());
    if (m_sortColumn < 0 || m_order.empty()) return;
    // Keys are read once, in row order, into one array: comparing rows in place would touch two
    // random rows of a large result per comparison (a cache miss each). Text becomes its rank
    // among the column's distinct values (a result holds few: labels, levels, bundles).
    const int column = m_sortColumn;
    std::vector<std::pair<double, std::size_t>> keyed;
    keyed.reserve(m_order.size());
    if (isTextColumn(column)) {
        std::unordered_map<std::string_view, double> rank;
        for (const std::size_t i : m_order) rank.emplace(textKey(m_rows[i], column), 0.0);
        std::vector<std::string_view> distinct;
        distinct.reserve(rank.size());
        for (const auto& entry : rank) distinct.push_back(entry.first);
        std::sort(distinct.begin(), distinct.end());
        for (std::size_t k = 0; k < distinct.size(); ++k)
            rank[distinct[k]] = static_cast<double>(k);
        for (const std::size_t i : m_order) keyed.emplace_back(rank[textKey(m_rows[i], column)], i);
    } else {
        for (const std::size_t i : m_order) keyed.emplace_back(numberKey(m_rows[i], column), i);
    }
    // Equal keys keep the query's order in either direction.
    if (m_sortOrder == Qt::AscendingOrder) {
        std::sort(keyed.begin(), keyed.end());
    } else {
        std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
            return a.first > b.first || (a.first == b.first && a.second < b.second);
        });
    }
    for (std::size_t k = 0; k < keyed.size(); ++k) m_order[k] = keyed[k].second;
}

void ResultTableModel::sort(int column, Qt::SortOrder order) {
    if (column >= columnCount()) return;
    relayout([&] {
        m_sortColumn = column;
        m_sortOrder = order;
        sortOrder();
    });
}

void ResultTableModel::relayout(const std::function<void()>& reorder) {
    emit layoutAboutToBeChanged({}, QAbstractItemModel::VerticalSortHint);
    // Selections and current cells follow their rows; a row the filter now hides loses them.
    const QModelIndexList before = persistentIndexList();
    std::vector<std::size_t> sources;
    for (const QModelIndex& i : before)
        sources.push_back(m_order[static_cast<std::size_t>(i.row())]);
    reorder();
    if (!before.isEmpty()) {
        std::vector<int> position(m_rows.size(), -1);
        for (std::size_t r = 0; r < m_order.size(); ++r) position[m_order[r]] = static_cast<int>(r);
        QModelIndexList after;
        for (qsizetype k = 0; k < before.size(); ++k) {
            const int row = position[sources[static_cast<std::size_t>(k)]];
            after << (row < 0 ? QModelIndex() : index(row, before[k].column()));
        }
        changePersistentIndexList(before, after);
    }
    emit layoutChanged({}, QAbstractItemModel::VerticalSortHint);
}

bool ResultTableModel::hasBundle(schema::RowId bundleId) const {
    return std::any_of(m_rows.begin(), m_rows.end(),
                       [&](const ResultRow& r) { return r.bundleId == bundleId; });
}

bool ResultTableModel::replaceBundleRows(schema::RowId bundleId, db::eql::ResultList rows) {
    std::vector<std::size_t> old;
    for (std::size_t i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].bundleId == bundleId) old.push_back(i);
    if (old.empty()) return false;
    bool sameItems = old.size() == rows.size();
    for (std::size_t k = 0; sameItems && k < old.size(); ++k) {
        const ResultRow& o = m_rows[old[k]];
        sameItems = o.startRowId == rows[k].startRowId && o.endRowId == rows[k].endRowId &&
                    o.missing == rows[k].missing;
    }
    if (sameItems) {
        // A moved boundary: the hits are the same items with new times, so the indices in
        // m_order stay valid and only the sort and the filter can move or hide a row.
        for (std::size_t k = 0; k < old.size(); ++k) m_rows[old[k]] = std::move(rows[k]);
        if (m_sortColumn >= 0 || !m_filter.isEmpty()) {
            relayout([this] { rebuildOrder(); });
        } else if (!m_order.empty()) {
            // Unsorted and unfiltered, visible row i is result row i.
            emit dataChanged(index(static_cast<int>(old.front()), 0),
                             index(static_cast<int>(old.back()), columnCount() - 1));
        }
        return true;
    }
    // A split or merge changed the bundle's hits: they take the old ones' place in the
    // query's order (a query's rows of one bundle are contiguous).
    beginResetModel();
    db::eql::ResultList merged;
    merged.reserve(m_rows.size() - old.size() + rows.size());
    for (std::size_t i = 0; i < m_rows.size(); ++i) {
        if (i == old.front())
            merged.insert(merged.end(), std::make_move_iterator(rows.begin()),
                          std::make_move_iterator(rows.end()));
        if (m_rows[i].bundleId != bundleId) merged.push_back(std::move(m_rows[i]));
    }
    m_rows = std::move(merged);
    rebuildOrder();
    endResetModel();
    return true;
}

int ResultTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_order.size());
}

int ResultTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(db::eql::resultColumns().size());
}

QString ResultTableModel::cellText(const db::eql::ResultRow& r, int column) {
    if (hidden(r, column)) return {};
    switch (column) {
        case 0:
            return QString::fromStdString(r.labels);
        case 1:
            return optionalNumber(r.startMs);
        case 2:
            return optionalNumber(r.endMs);
        case 3:
            return QString::fromStdString(r.session);
        case 4:
            return QString::fromStdString(r.bundle);
        case 5:
            return QString::number(r.startItemId);
        case 6:
            return QString::number(r.endItemId);
        case 7:
            return QString::fromStdString(r.level);
        case 8:
            return QString::fromStdString(r.attribute);
        case 9:
            return QString::number(r.startItemSeqIdx);
        case 10:
            return QString::number(r.endItemSeqIdx);
        case 11:
            return QString::fromStdString(r.type);
        case 12:
            return optionalInt(r.sampleStart);
        case 13:
            return optionalInt(r.sampleEnd);
        case 14:
            return QString::number(r.sampleRate, 'g', 10);
        default:
            return {};
    }
}

QVariant ResultTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    if (role == Qt::DisplayRole) return cellText(row(index.row()), index.column());
    if (role == Qt::TextAlignmentRole) {
        const int c = index.column();
        const bool numeric = c == 1 || c == 2 || c == 5 || c == 6 || c == 9 || c == 10 || c >= 12;
        return QVariant::fromValue(numeric ? Qt::AlignRight | Qt::AlignVCenter
                                           : Qt::AlignLeft | Qt::AlignVCenter);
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
            out << (c ? "," : "")
                << csvField(ResultTableModel::cellText(r, static_cast<int>(c)).toStdString());
        }
        out << '\n';
    }
}

void writeCsvLine(std::ostream& out, const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) out << (c ? "," : "") << csvField(cells[c]);
    out << '\n';
}

}  // namespace prosodb::studio
