// app/charts/plot_file.cpp: choosing the file format of a plot by its extension.
#include "app/charts/plot_file.h"

#include <algorithm>
#include <cctype>
#include <string>

#include <fmt/format.h>

#include "app/charts/figure_renderer.h"
#include "app/charts/gui_application.h"
#include "schema/error.h"

namespace prosodb::charts {

void writeFigure(const ComparisonFigure& figure,
                 const std::filesystem::path& path,
                 const PlotSize& size) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension != ".png" && extension != ".svg")
        throw schema::Error(schema::ErrorKind::kInvalidArgument, path.string(),
                            fmt::format("a plot is written as .png or .svg, not '{}'", extension));
    try {
        validateFigure(figure);
        validatePlotSize(resolvePlotSize(figure, size));
    } catch (const schema::Error& e) {
        throw e.within(path.string());
    }
    const GuiApplicationScope app;
    if (extension == ".png")
        writeFigurePng(figure, path, size);
    else
        writeFigureSvg(figure, path, size);
}

}  // namespace prosodb::charts
