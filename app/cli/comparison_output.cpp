// app/cli/comparison_output.cpp: a group comparison as JSON, tidy rows, text tables and a chart
// figure, with their synthetic marks.
#include "app/cli/comparison_output.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/cli/result_output.h"

namespace prosodb::cli {

using analysis::Comparison;
using analysis::SyntheticComparison;

namespace {

// After a synthetic measure's or curve's name in the text tables.
constexpr const char* kTableMark = " *";

using OrderedJson = nlohmann::ordered_json;

OrderedJson number(double v) {
    return std::isfinite(v) ? OrderedJson(v) : OrderedJson(nullptr);
}

const char* statusName(fitting::TestStatus s) {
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

std::string comparisonCell(double v, int digits = 4) {
    if (std::isnan(v)) return "NA";
    if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
    return formatNumber(v, digits);
}

std::string pCell(double p) {
    if (std::isnan(p)) return "NA";
    return p < 1e-4 ? fmt::format("{:.2e}", p) : formatNumber(p, 4);
}

bool has(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

bool syntheticCurve(const std::optional<SyntheticComparison>& s, const std::string& track) {
    return s && has(s->curves, track);
}
bool syntheticMeasure(const std::optional<SyntheticComparison>& s, const std::string& name) {
    return s && has(s->measures, name);
}

const char* flag(bool value) {
    return value ? "true" : "false";
}

}  // namespace

nlohmann::ordered_json comparisonJson(const Comparison& c,
                                      const std::optional<SyntheticComparison>& synthetic) {
    OrderedJson groups = OrderedJson::array();
    for (const auto& g : c.groups) {
        groups.push_back(
            {{"label", g.label},
             {"eql", g.eql},
             {"n", g.n},
             {"duration_ms",
              {{"mean", number(g.durationMs.mean)}, {"sd", number(g.durationMs.sd)}}}});
    }
    OrderedJson curves = OrderedJson::array();
    for (const auto& curve : c.curves) {
        OrderedJson perGroup = OrderedJson::array();
        for (std::size_t g = 0; g < curve.groups.size(); ++g) {
            OrderedJson n = OrderedJson::array(), mean = OrderedJson::array(),
                        sd = OrderedJson::array();
            for (const auto& s : curve.groups[g]) {
                n.push_back(s.n);
                mean.push_back(number(s.mean));
                sd.push_back(number(s.sd));
            }
            perGroup.push_back(
                {{"label", c.groups[g].label}, {"n", n}, {"mean", mean}, {"sd", sd}});
        }
        curves.push_back({{"track", curve.track},
                          {"unit", curve.unit},
                          {"synthetic", syntheticCurve(synthetic, curve.track)},
                          {"times_norm", curve.x},
                          {"groups", perGroup}});
    }
    OrderedJson measures = OrderedJson::array();
    for (const auto& m : c.measures) {
        OrderedJson perGroup = OrderedJson::array(), tests = OrderedJson::array();
        for (std::size_t g = 0; g < m.groups.size(); ++g) {
            perGroup.push_back({{"label", c.groups[g].label},
                                {"n", m.groups[g].n},
                                {"mean", number(m.groups[g].mean)},
                                {"sd", number(m.groups[g].sd)}});
        }
        for (const auto& p : m.pairs) {
            tests.push_back({{"group_a", c.groups[p.a].label},
                             {"group_b", c.groups[p.b].label},
                             {"t", number(p.welch.t)},
                             {"df", number(p.welch.df)},
                             {"p", number(p.welch.p)},
                             {"cohens_d", number(p.cohensD)},
                             {"status", statusName(p.welch.status)}});
        }
        measures.push_back({{"name", m.name},
                            {"unit", m.unit},
                            {"synthetic", syntheticMeasure(synthetic, m.name)},
                            {"groups", perGroup},
                            {"tests", tests}});
    }
    const OrderedJson note = synthetic ? OrderedJson(analysis::syntheticMarkerText(synthetic->note))
                                       : OrderedJson(nullptr);
    return {{"synthetic_note", note},
            {"points", c.points},
            {"context_s", c.contextSeconds},
            {"speaker_normalisation", analysis::normalisationName(c.speakerNormalisation)},
            {"corrected_tracks", c.correctedTracks},
            {"groups", groups},
            {"curves", curves},
            {"measures", measures}};
}

// One tidy table: a `section` column tells groups, measures, tests and curve points apart.
std::vector<std::vector<std::string>> comparisonRows(
    const Comparison& c, const std::optional<SyntheticComparison>& synthetic) {
    std::vector<std::vector<std::string>> rows;
    rows.push_back({"section", "name", "unit", "group", "group_b", "point", "times_norm", "n",
                    "mean", "sd", "t", "df", "p", "cohens_d", "speaker_normalisation",
                    "synthetic"});
    for (const auto& g : c.groups) {
        rows.push_back({"group", g.eql, "ms", g.label, "", "", "", std::to_string(g.n),
                        dataNumber(g.durationMs.mean), dataNumber(g.durationMs.sd), "", "", "", "",
                        flag(false)});
    }
    for (const auto& m : c.measures) {
        const char* marked = flag(syntheticMeasure(synthetic, m.name));
        for (std::size_t g = 0; g < m.groups.size(); ++g) {
            rows.push_back({"measure", m.name, m.unit, c.groups[g].label, "", "", "",
                            std::to_string(m.groups[g].n), dataNumber(m.groups[g].mean),
                            dataNumber(m.groups[g].sd), "", "", "", "", marked});
        }
        for (const auto& p : m.pairs) {
            rows.push_back({"test", m.name, m.unit, c.groups[p.a].label, c.groups[p.b].label, "",
                            "", "", "", "", dataNumber(p.welch.t), dataNumber(p.welch.df),
                            dataNumber(p.welch.p), dataNumber(p.cohensD), marked});
        }
    }
    for (const auto& curve : c.curves) {
        const char* marked = flag(syntheticCurve(synthetic, curve.track));
        for (std::size_t g = 0; g < curve.groups.size(); ++g) {
            for (std::size_t i = 0; i < curve.x.size(); ++i) {
                const auto& s = curve.groups[g][i];
                rows.push_back({"curve", curve.track, curve.unit, c.groups[g].label, "",
                                std::to_string(i + 1), dataNumber(curve.x[i]), std::to_string(s.n),
                                dataNumber(s.mean), dataNumber(s.sd), "", "", "", "", marked});
            }
        }
    }
    // Every row says how its values were normalised (durations never are), before `synthetic`,
    // which stays last.
    for (std::size_t r = 1; r < rows.size(); ++r)
        rows[r].insert(rows[r].end() - 1,
                       rows[r][0] == "group" || rows[r][1] == "duration"
                           ? "none"
                           : analysis::normalisationName(c.speakerNormalisation));
    return rows;
}

void printComparisonTables(std::ostream& out,
                           const Comparison& c,
                           const std::optional<SyntheticComparison>& synthetic) {
    if (synthetic) {
        out << analysis::syntheticMarkerText(synthetic->note) << "; the measures and curves marked"
            << kTableMark << " come from it\n\n";
    }
    if (c.speakerNormalisation != analysis::Normalisation::kNone)
        out << "speaker normalisation: " << analysis::normalisationName(c.speakerNormalisation)
            << " (per speaker over the whole corpus; durations are not normalised)\n\n";
    if (!c.correctedTracks.empty()) out << correctedTracksText(c.correctedTracks) << "\n\n";
    const auto measureName = [&](const std::string& name) {
        return syntheticMeasure(synthetic, name) ? name + kTableMark : name;
    };
    Table groups({"group", "query", "n", "duration_ms", "sd"}, {false, false, true, true, true});
    for (const auto& g : c.groups)
        groups.add({g.label, g.eql, std::to_string(g.n), comparisonCell(g.durationMs.mean, 2),
                    comparisonCell(g.durationMs.sd, 2)});
    groups.print(out);
    if (!c.measures.empty()) {
        out << '\n';
        Table measures({"measure", "unit", "group", "n", "mean", "sd"},
                       {false, false, false, true, true, true});
        for (const auto& m : c.measures) {
            for (std::size_t g = 0; g < m.groups.size(); ++g) {
                measures.add({measureName(m.name), m.unit, c.groups[g].label,
                              std::to_string(m.groups[g].n), comparisonCell(m.groups[g].mean),
                              comparisonCell(m.groups[g].sd)});
            }
        }
        measures.print(out);
        out << '\n';
        Table tests({"measure", "group_a", "group_b", "t", "df", "p", "cohens_d"},
                    {false, false, false, true, true, true, true});
        for (const auto& m : c.measures) {
            for (const auto& p : m.pairs) {
                tests.add({measureName(m.name), c.groups[p.a].label, c.groups[p.b].label,
                           comparisonCell(p.welch.t, 3), comparisonCell(p.welch.df, 2),
                           pCell(p.welch.p), comparisonCell(p.cohensD, 3)});
            }
        }
        tests.print(out);
    }
    for (const auto& curve : c.curves) {
        out << '\n'
            << "curve " << curve.track << (curve.unit.empty() ? "" : " (" + curve.unit + ")")
            << (syntheticCurve(synthetic, curve.track) ? kTableMark : "") << ", mean (sd) at "
            << c.points << " normalised points\n";
        std::vector<std::string> header{"times_norm"};
        for (const auto& g : c.groups) header.push_back(g.label);
        Table table(header, std::vector<bool>(header.size(), true));
        for (std::size_t i = 0; i < curve.x.size(); ++i) {
            std::vector<std::string> row{formatNumber(curve.x[i], 4)};
            for (const auto& perGroup : curve.groups) {
                const auto& s = perGroup[i];
                row.push_back(s.n == 0 ? "NA"
                                       : fmt::format("{} ({}) n={}", comparisonCell(s.mean, 2),
                                                     comparisonCell(s.sd, 2), s.n));
            }
            table.add(row);
        }
        table.print(out);
    }
}

#ifdef PROSODB_COMPARE_PLOT
charts::ComparisonFigure comparisonFigure(const Comparison& c,
                                          const std::optional<SyntheticComparison>& synthetic) {
    charts::ComparisonFigure figure = charts::comparisonFigure(c);
    if (synthetic) charts::markSynthetic(figure, c, *synthetic);
    return figure;
}
#endif

}  // namespace prosodb::cli
