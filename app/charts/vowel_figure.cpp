// app/charts/vowel_figure.cpp: tokens, ellipses and means on reversed F2/F1 axes.
#include "app/charts/vowel_figure.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/charts/palette.h"

namespace prosodb::charts {

Outline ellipseOutline(const analysis::Ellipse& e, int points) {
    Outline o;
    const double c = std::cos(e.angle), s = std::sin(e.angle);
    for (int i = 0; i < points; ++i) {
        const double t = 2.0 * std::numbers::pi * i / points;
        const double u = e.semiAxis1 * std::cos(t), v = e.semiAxis2 * std::sin(t);
        o.x.push_back(e.centreF2 + u * c - v * s);
        o.y.push_back(e.centreF1 + u * s + v * c);
    }
    return o;
}

ComparisonFigure vowelFigure(const analysis::VowelSpace& space, const VowelFigureOptions& options) {
    ScatterPanel panel;
    const std::string unit = space.unit;
    panel.xLabel = fmt::format("F2 ({})", unit);
    panel.yLabel = fmt::format("F1 ({})", unit);
    panel.reverseX = panel.reverseY = true;
    panel.legend = space.groups.size() <= kVowelLegendGroups;
    for (std::size_t i = 0; i < space.groups.size(); ++i) {
        const analysis::VowelGroup& g = space.groups[i];
        ScatterGroup group;
        if (i >= kPaletteSize) {
            Rgb c = paletteColour(i);
            const auto darker = [](std::uint8_t v) { return static_cast<std::uint8_t>(v * 0.55); };
            group.colour = Rgb{darker(c.r), darker(c.g), darker(c.b)};
        }
        group.name = fmt::format("{} (n = {})", g.label, g.n);
        // Without a legend the counts go on the plot, beside each label.
        group.label = panel.legend ? g.label : fmt::format("{} ({})", g.label, g.n);
        group.centreX = g.meanF2;
        group.centreY = g.meanF1;
        if (options.points)
            for (const analysis::VowelToken& t : space.tokens)
                if (t.group == g.label) {
                    group.x.push_back(t.f2);
                    group.y.push_back(t.f1);
                }
        if (g.n >= 2) {
            if (options.sdEllipses)
                group.outlines.push_back(ellipseOutline(analysis::sdEllipse(g)));
            if (options.confidenceEllipses) {
                Outline o = ellipseOutline(analysis::confidenceEllipse(g));
                o.dashed = true;
                group.outlines.push_back(std::move(o));
            }
        }
        panel.groups.push_back(std::move(group));
    }
    ComparisonFigure figure;
    figure.title = options.title.empty() ? "Vowel space" : options.title;
    std::vector<std::string> ellipses;
    if (options.sdEllipses) ellipses.emplace_back("2 sd");
    if (options.confidenceEllipses) ellipses.emplace_back("95 % CI of the mean (dashed)");
    figure.caption = fmt::format(
        "F1, F2 {}; normalisation: {}; ellipses: {}",
        space.options.at == analysis::VowelMeasure::kMid ? "at the midpoint" : "segment means",
        analysis::normalisationName(space.normalisation),
        ellipses.empty() ? std::string("none") : fmt::format("{}", fmt::join(ellipses, ", ")));
    figure.panels.emplace_back(std::move(panel));
    return figure;
}

}  // namespace prosodb::charts
