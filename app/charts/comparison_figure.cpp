// app/charts/comparison_figure.cpp: curves to curve panels, measures to bar panels grouped by unit.
#include "app/charts/comparison_figure.h"

#include <algorithm>
#include <map>
#include <variant>

#include <fmt/format.h>

namespace prosodb::charts {

namespace {

// A bar panel's title from what its measures share: their unit, or the parameter statistic.
std::string measurePanelTitle(const std::string& key) {
    if (key == "param mid") return "parameters at the midpoint";
    if (key == "param extreme") return "parameters at their extreme";
    if (key == "Hz") return "F0 measures";
    if (key == "dB") return "intensity measures";
    if (key == "ms") return "duration";
    if (key == "mm") return "distances between markers";
    return key.empty() ? "measures" : "measures in " + key;
}

// "0.5", "0.25": the context without trailing zeros.
std::string seconds(double s) {
    std::string text = fmt::format("{:.6f}", s);
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
    return text;
}

}  // namespace

ComparisonFigure comparisonFigure(const analysis::Comparison& c) {
    ComparisonFigure figure;
    figure.caption =
        c.contextSeconds > 0
            ? fmt::format("bands and error bars: ± 1 sd; curves include {} s of context",
                          seconds(c.contextSeconds))
            : "bands and error bars: ± 1 sd";
    for (const auto& curve : c.curves) {
        CurvePanel panel;
        panel.title = curve.track;
        panel.xLabel = "normalised time (%)";
        panel.yLabel =
            curve.unit.empty() ? curve.track : fmt::format("{} ({})", curve.track, curve.unit);
        for (std::size_t g = 0; g < curve.groups.size(); ++g) {
            CurveSeries series;
            series.name = fmt::format("{} (n = {})", c.groups[g].label, c.groups[g].n);
            for (std::size_t i = 0; i < curve.x.size(); ++i) {
                series.x.push_back(curve.x[i] * 100.0);
                series.mean.push_back(curve.groups[g][i].mean);
                series.sd.push_back(curve.groups[g][i].sd);
            }
            panel.series.push_back(std::move(series));
        }
        figure.panels.emplace_back(std::move(panel));
    }
    std::map<std::string, BarPanel> panels;
    std::vector<std::string> order;
    for (const auto& m : c.measures) {
        std::string key = m.unit;
        if (m.name.rfind("param:", 0) == 0)
            key = m.name.substr(m.name.rfind(':') + 1) == "mid" ? "param mid" : "param extreme";
        if (!panels.count(key)) {
            order.push_back(key);
            BarPanel& panel = panels[key];
            panel.title = measurePanelTitle(key);
            panel.yLabel = key.rfind("param", 0) == 0
                               ? "parameter value"
                               : fmt::format("value ({})", m.unit.empty() ? "-" : m.unit);
            for (const auto& g : c.groups)
                panel.groups.push_back({g.label, {}, {}, std::nullopt, {}});
        }
        BarPanel& panel = panels[key];
        panel.categories.push_back(m.name);
        for (std::size_t g = 0; g < m.groups.size(); ++g) {
            panel.groups[g].mean.push_back(m.groups[g].mean);
            panel.groups[g].sd.push_back(m.groups[g].sd);
        }
    }
    for (const std::string& key : order) figure.panels.emplace_back(std::move(panels[key]));
    return figure;
}

void markFigureSynthetic(ComparisonFigure& figure) {
    figure.title = analysis::syntheticMarkerText(std::string(analysis::kSyntheticMark) +
                                                 ": prosodb synth-mocap");
}

void markPanelSynthetic(Panel& panel) {
    std::visit(
        [](auto& p) {
            p.title += std::string(p.title.empty() ? "" : " ") + "(" +
                       analysis::kSyntheticDataMarker + ")";
        },
        panel);
}

void markSynthetic(ComparisonFigure& figure,
                   const analysis::Comparison& c,
                   const analysis::SyntheticComparison& synthetic) {
    markFigureSynthetic(figure);
    const auto has = [](const std::vector<std::string>& names, const std::string& name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
        bool marked = false;
        if (i < c.curves.size()) {
            marked = has(synthetic.curves, c.curves[i].track);
        } else if (const auto* bars = std::get_if<BarPanel>(&figure.panels[i])) {
            marked = std::any_of(bars->categories.begin(), bars->categories.end(),
                                 [&](const std::string& m) { return has(synthetic.measures, m); });
        }
        if (marked) markPanelSynthetic(figure.panels[i]);
    }
}

}  // namespace prosodb::charts
