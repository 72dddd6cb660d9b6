// app/charts/figure.cpp: checking a figure before any Qt object is made for it.
#include "app/charts/figure.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::charts {

namespace {

using schema::Error;
using schema::ErrorKind;

[[noreturn]] void fail(std::size_t panel, const std::string& title, const std::string& what) {
    const std::string name = title.empty() ? fmt::format("panel {}", panel + 1)
                                           : fmt::format("panel {} '{}'", panel + 1, title);
    throw Error(ErrorKind::kInvalidArgument, "figure", fmt::format("{}: {}", name, what));
}

bool validSd(double sd) {
    return std::isnan(sd) || (std::isfinite(sd) && sd >= 0.0);
}

void checkCurves(std::size_t index, const CurvePanel& panel) {
    if (panel.series.empty()) fail(index, panel.title, "has no series");
    for (const CurveSeries& s : panel.series) {
        const std::string who = fmt::format("series '{}'", s.name);
        if (s.mean.size() != s.x.size())
            fail(index, panel.title,
                 fmt::format("{} has {} x values but {} means", who, s.x.size(), s.mean.size()));
        if (!s.sd.empty() && s.sd.size() != s.x.size())
            fail(index, panel.title,
                 fmt::format("{} has {} x values but {} sds", who, s.x.size(), s.sd.size()));
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (!std::isfinite(s.x[i]))
                fail(index, panel.title,
                     fmt::format("{}: x value {} at point {} is not finite", who, s.x[i], i));
            if (std::isinf(s.mean[i]))
                fail(index, panel.title,
                     fmt::format("{}: mean {} at point {} is infinite", who, s.mean[i], i));
            if (!s.sd.empty() && !validSd(s.sd[i]))
                fail(index, panel.title,
                     fmt::format("{}: sd {} at point {} is not ≥ 0", who, s.sd[i], i));
        }
    }
}

void checkBars(std::size_t index, const BarPanel& panel) {
    if (panel.categories.empty()) fail(index, panel.title, "has no categories");
    if (panel.groups.empty()) fail(index, panel.title, "has no groups");
    for (const BarGroup& g : panel.groups) {
        const std::string who = fmt::format("group '{}'", g.name);
        const std::size_t n = panel.categories.size();
        if (g.mean.size() != n)
            fail(index, panel.title,
                 fmt::format("{} has {} means for {} categories", who, g.mean.size(), n));
        if (!g.sd.empty() && g.sd.size() != n)
            fail(index, panel.title,
                 fmt::format("{} has {} sds for {} categories", who, g.sd.size(), n));
        if (!g.flagged.empty() && g.flagged.size() != n)
            fail(index, panel.title,
                 fmt::format("{} has {} flags for {} categories", who, g.flagged.size(), n));
        for (std::size_t c = 0; c < n; ++c) {
            if (std::isinf(g.mean[c]))
                fail(index, panel.title,
                     fmt::format("{}: mean {} of '{}' is infinite", who, g.mean[c],
                                 panel.categories[c]));
            if (!g.sd.empty() && !validSd(g.sd[c]))
                fail(
                    index, panel.title,
                    fmt::format("{}: sd {} of '{}' is not ≥ 0", who, g.sd[c], panel.categories[c]));
        }
    }
}

void checkScatterPoints(std::size_t index,
                        const std::string& title,
                        const std::string& who,
                        const std::vector<double>& x,
                        const std::vector<double>& y) {
    if (x.size() != y.size())
        fail(index, title,
             fmt::format("{} has {} x values but {} y values", who, x.size(), y.size()));
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            fail(index, title,
                 fmt::format("{}: point {} ({}, {}) is not finite", who, i, x[i], y[i]));
}

void checkScatter(std::size_t index, const ScatterPanel& panel) {
    if (panel.groups.empty()) fail(index, panel.title, "has no groups");
    for (const ScatterGroup& g : panel.groups) {
        const std::string who = fmt::format("group '{}'", g.name);
        checkScatterPoints(index, panel.title, who, g.x, g.y);
        for (const Outline& o : g.outlines)
            checkScatterPoints(index, panel.title, who + "'s outline", o.x, o.y);
        if (std::isinf(g.centreX) || std::isinf(g.centreY))
            fail(index, panel.title, fmt::format("{}: its centre is infinite", who));
    }
}

}  // namespace

int figureColumns(const ComparisonFigure& figure) {
    const int panels = static_cast<int>(figure.panels.size());
    if (panels == 0) return 1;
    int columns = figure.columns;
    if (columns <= 0) columns = panels == 1 ? 1 : panels <= 4 ? 2 : 3;
    return std::min(columns, panels);
}

void validateFigure(const ComparisonFigure& figure) {
    if (figure.panels.empty())
        throw Error(ErrorKind::kInvalidArgument, "figure", "has no panels to draw");
    if (figure.columns < 0)
        throw Error(ErrorKind::kInvalidArgument, "figure",
                    fmt::format("{} columns is negative", figure.columns));
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
        const Panel& panel = figure.panels[i];
        std::visit(
            [&](const auto& p) {
                using P = std::decay_t<decltype(p)>;
                if constexpr (std::is_same_v<P, CurvePanel>)
                    checkCurves(i, p);
                else if constexpr (std::is_same_v<P, BarPanel>)
                    checkBars(i, p);
                else
                    checkScatter(i, p);
            },
            panel);
    }
}

bool panelHasData(const Panel& panel) {
    auto finite = [](const std::vector<double>& v) {
        return std::any_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
    };
    return std::visit(
        [&](const auto& p) {
            using P = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<P, CurvePanel>)
                return std::any_of(p.series.begin(), p.series.end(),
                                   [&](const CurveSeries& s) { return finite(s.mean); });
            else if constexpr (std::is_same_v<P, BarPanel>)
                return std::any_of(p.groups.begin(), p.groups.end(),
                                   [&](const BarGroup& g) { return finite(g.mean); });
            else
                return std::any_of(p.groups.begin(), p.groups.end(), [](const ScatterGroup& g) {
                    return !g.x.empty() || std::isfinite(g.centreX);
                });
        },
        panel);
}

}  // namespace prosodb::charts
