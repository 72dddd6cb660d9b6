// app/studio/panels/compare_panel_table.cpp: measures × pairs as rows, rounded for the eye and in
// full for CSV.
#include "app/studio/panels/compare_panel_table.h"

#include <cmath>
#include <limits>
#include <ostream>

#include "app/analysis/viseme_library_json.h"
#include "app/studio/models/result_table_model.h"

namespace prosodb::studio {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* statusText(fitting::TestStatus s) {
    switch (s) {
        case fitting::TestStatus::kOk:
            return "ok";
        case fitting::TestStatus::kTooFewSamples:
            return "too few samples";
        case fitting::TestStatus::kZeroVariance:
            return "zero variance";
    }
    return "";
}

QString numberText(double v, char format, int precision) {
    if (std::isnan(v)) return QStringLiteral("NA");
    if (std::isinf(v)) return v > 0 ? QStringLiteral("Inf") : QStringLiteral("-Inf");
    return QString::number(v, format, precision);
}

QString pText(double p) {
    if (std::isfinite(p) && p > 0 && p < 1e-4) return QString::number(p, 'e', 2);
    return numberText(p, 'g', 4);
}

}  // namespace

ComparisonTableModel::ComparisonTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ComparisonTableModel::setComparison(analysis::Comparison comparison) {
    beginResetModel();
    m_comparison = std::move(comparison);
    m_rows.clear();
    for (std::size_t m = 0; m < m_comparison.measures.size(); ++m) {
        for (std::size_t p = 0; p < m_comparison.measures[m].pairs.size(); ++p)
            m_rows.push_back({m, p});
    }
    endResetModel();
}

int ComparisonTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int ComparisonTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumns;
}

QVariant ComparisonTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= static_cast<int>(m_rows.size())) return {};
    const Row& row = m_rows[static_cast<std::size_t>(index.row())];
    const analysis::MeasureComparison& m = m_comparison.measures[row.measure];
    const analysis::PairComparison& pair = m.pairs[row.pair];
    const fitting::SampleSummary& a = m.groups[pair.a];
    const fitting::SampleSummary& b = m.groups[pair.b];
    const auto& groups = m_comparison.groups;
    if (role == Qt::ToolTipRole) {
        if (pair.welch.status == fitting::TestStatus::kOk) return {};
        return QString::fromUtf8(statusText(pair.welch.status));
    }
    if (role == Qt::TextAlignmentRole) {
        const bool text = index.column() == kMeasure || index.column() == kUnit ||
                          index.column() == kGroupA || index.column() == kGroupB;
        return QVariant::fromValue(
            static_cast<int>((text ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter));
    }
    if (role != Qt::DisplayRole && role != kValueRole) return {};
    const bool value = role == kValueRole;
    auto number = [&](double v, char format, int precision) -> QVariant {
        return value ? QVariant(v) : QVariant(numberText(v, format, precision));
    };
    switch (index.column()) {
        case kMeasure:
            return QString::fromStdString(m.name);
        case kUnit:
            return QString::fromStdString(m.unit);
        case kGroupA:
            return QString::fromStdString(groups[pair.a].label);
        case kNA:
            return static_cast<qulonglong>(a.n);
        case kMeanA:
            return number(a.mean, 'g', 4);
        case kSdA:
            return number(a.sd, 'g', 4);
        case kGroupB:
            return QString::fromStdString(groups[pair.b].label);
        case kNB:
            return static_cast<qulonglong>(b.n);
        case kMeanB:
            return number(b.mean, 'g', 4);
        case kSdB:
            return number(b.sd, 'g', 4);
        case kT:
            return number(pair.welch.t, 'f', 3);
        case kDf:
            return number(pair.welch.df, 'f', 1);
        case kP:
            return value ? QVariant(pair.welch.p) : QVariant(pText(pair.welch.p));
        case kD:
            return number(pair.cohensD, 'f', 3);
        default:
            return {};
    }
}

QVariant ComparisonTableModel::headerData(int section,
                                          Qt::Orientation orientation,
                                          int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole || section < 0 ||
        section >= kColumns)
        return {};
    static const QStringList kHeaders{
        tr("measure"), tr("unit"), tr("group A"), tr("n"), tr("mean"), tr("sd"), tr("group B"),
        tr("n"),       tr("mean"), tr("sd"),      tr("t"), tr("df"),   tr("p"),  tr("Cohen's d")};
    return kHeaders[section];
}

const std::vector<std::string>& comparisonTableColumns() {
    static const std::vector<std::string> kColumnNames{
        "measure", "unit", "group_a", "n_a", "mean_a", "sd_a",     "group_b", "n_b",
        "mean_b",  "sd_b", "t",       "df",  "p",      "cohens_d", "status"};
    return kColumnNames;
}

void writeComparisonTableCsv(std::ostream& out, const analysis::Comparison& c) {
    using analysis::visemeCsvNumber;
    writeCsvLine(out, comparisonTableColumns());
    for (const analysis::MeasureComparison& m : c.measures) {
        for (const analysis::PairComparison& pair : m.pairs) {
            const fitting::SampleSummary& a = m.groups[pair.a];
            const fitting::SampleSummary& b = m.groups[pair.b];
            writeCsvLine(out, {m.name, m.unit, c.groups[pair.a].label, std::to_string(a.n),
                               visemeCsvNumber(a.n ? a.mean : kNaN), visemeCsvNumber(a.sd),
                               c.groups[pair.b].label, std::to_string(b.n),
                               visemeCsvNumber(b.n ? b.mean : kNaN), visemeCsvNumber(b.sd),
                               visemeCsvNumber(pair.welch.t), visemeCsvNumber(pair.welch.df),
                               visemeCsvNumber(pair.welch.p), visemeCsvNumber(pair.cohensD),
                               statusText(pair.welch.status)});
        }
    }
}

}  // namespace prosodb::studio
