// app/charts/figure.h: what a comparison figure shows, as plain values without Qt, so that the
// CLI and the pipeline can describe a plot and the charts library alone draws it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace prosodb::charts {

// An sRGB colour, 0–255 per channel.
struct Rgb {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
    friend bool operator==(const Rgb&, const Rgb&) = default;
};

// One group's curve: the mean drawn as a line, mean − sd … mean + sd as a translucent band.
struct CurveSeries {
    std::string name;          // Legend entry, e.g. "AH1 (n = 42)".
    std::vector<double> x;     // In the panel's x unit; finite. Usually increasing.
    std::vector<double> mean;  // One per x, in the panel's y unit; NaN where the group has no
                               // value (an F0 point unvoiced in every hit): the line breaks there.
    std::vector<double> sd;  // One per x, ≥ 0, or empty for no band; NaN: no band at that point.
    std::optional<Rgb> colour;  // Default: the palette colour of the series' index in its panel.
};

// Curves against a shared x axis (time-normalised points, or milliseconds from the onset).
struct CurvePanel {
    std::string title;   // Above the plot, e.g. "F0"; empty: none.
    std::string xLabel;  // Axis title with its unit, e.g. "normalised time (%)".
    std::string yLabel;  // Axis title with its unit, e.g. "F0 (Hz)".
    std::vector<CurveSeries> series;
};

// One group's bars: one bar per category of its panel, with an error bar of ± sd.
struct BarGroup {
    std::string name;           // Legend entry.
    std::vector<double> mean;   // One per category of the panel; NaN: no bar for that category.
    std::vector<double> sd;     // One per category, ≥ 0, or empty for no error bars; NaN: none.
    std::optional<Rgb> colour;  // Default: the palette colour of the group's index in its panel.
    // One per category, or empty for none: a flagged bar gets a black triangle at its foot, so
    // that a bar of height 0 that matters (a phoneme without tokens) is seen.
    std::vector<bool> flagged;
};

// Scalar measures sharing one unit (durations in ms, F0 means and peaks in Hz) as grouped bars:
// one cluster per category, one bar per group. Bars start at zero.
struct BarPanel {
    std::string title;                    // Above the plot; empty: none.
    std::string yLabel;                   // Axis title with its unit, e.g. "duration (ms)".
    std::vector<std::string> categories;  // Cluster labels under the x axis, e.g. "mean F0".
    std::vector<BarGroup> groups;
    std::string flagLabel;  // The legend entry of the flags; empty: "flagged".
};

// A closed outline (an ellipse as a polygon), in the panel's units.
struct Outline {
    std::vector<double> x, y;  // As many of each, finite; drawn closed.
    bool dashed = false;
};

// One group of a scatter: its points, outlines and centre in its colour.
struct ScatterGroup {
    std::string name;      // Legend entry, e.g. "AH0 (n = 12)".
    std::string label;     // Drawn beside the centre, e.g. "AH0"; empty: none.
    double centreX = 0.0;  // The centre (a group mean), drawn as a larger marker; NaN: none.
    double centreY = 0.0;
    std::vector<double> x, y;  // Points (tokens), as many of each, finite; may be empty.
    std::vector<Outline> outlines;
    std::optional<Rgb> colour;  // Default: the palette colour of the group's index in its panel.
};

// Points with outlines on value axes, either of which may run reversed (a vowel chart has F2
// decreasing to the right and F1 decreasing upwards).
struct ScatterPanel {
    std::string title;
    std::string xLabel;
    std::string yLabel;
    bool reverseX = false;
    bool reverseY = false;
    bool legend = true;  // False: no legend (the groups' labels name them on the plot).
    std::vector<ScatterGroup> groups;
};

using Panel = std::variant<CurvePanel, BarPanel, ScatterPanel>;

// Panels laid out in a grid, row by row, under an optional title and over an optional caption.
struct ComparisonFigure {
    std::string title;    // Above every panel; empty: none.
    std::string caption;  // Below every panel, e.g. "bands and error bars: ± 1 sd"; empty: none.
    std::vector<Panel> panels;
    int columns = 0;  // Panels per row, ≥ 0; 0 chooses: 1 for one panel, 2 up to four, 3 beyond.
};

// The number of panels per row `figure` is drawn with (its columns, or the automatic choice),
// never more than its number of panels; 1 for a figure without panels.
int figureColumns(const ComparisonFigure& figure);

// Checks that `figure` can be drawn: at least one panel; every curve panel with a series, every
// bar panel with a category and a group, every scatter panel with a group whose points and
// outlines have as many x as y, all finite; every series and group with as many values (and
// flags) as its x points or categories; finite x, no infinite mean, sd ≥ 0 or NaN; columns ≥ 0. A
// panel whose means are all NaN (a group without hits, a track no hit has) is valid: it is drawn
// empty, titled "no data". Throws schema::Error (kInvalidArgument, where "figure") naming the panel
// (by number from 1 and title), the series and the problem.
void validateFigure(const ComparisonFigure& figure);

// Whether `panel` has at least one finite mean to draw.
bool panelHasData(const Panel& panel);

}  // namespace prosodb::charts
