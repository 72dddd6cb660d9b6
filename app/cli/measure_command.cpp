// app/cli/measure_command.cpp: `prosodb measure CORPUS --take T --measure NAME=A,B ...`.
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/take_measures.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addMeasureCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        schema::RowId take = 0;
        std::vector<std::string> measures;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "measure",
        "Store distances between markers of a take (lip aperture, mouth width, jaw opening, lip "
        "protrusion) as tracks of its bundle named <take>.<measure>");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("--take", options->take, "Id of the take, usually a head-aligned one")
        ->required();
    command
        ->add_option(
            "--measure", options->measures,
            "NAME=A,B: the distance from marker A to marker B in mm (A1+A2 for a midpoint); "
            "lip_protrusion is given relative to its median, e.g. "
            "--measure lip_aperture=sk:ULIP,sk:LLIP --measure "
            "lip_protrusion=jig1:LOWV,sk:ULIP+sk:LLIP")
        ->required();
    command->callback([options] {
        std::vector<fitting::MarkerMeasure> measures;
        for (const std::string& text : options->measures)
            measures.push_back(fitting::parseMarkerMeasure(text));
        db::Corpus corpus = db::Corpus::open(options->corpus);
        const auto tracks = pipeline::storeTakeMeasures(corpus, options->take, measures);
        Table table({"track", "frames", "missing", "mean_mm"}, {false, true, true, true});
        for (const schema::Track& t : tracks) {
            double sum = 0;
            std::size_t n = 0;
            for (double v : t.values) {
                if (std::isnan(v)) continue;
                sum += v;
                ++n;
            }
            table.add({t.name, std::to_string(t.values.size()), std::to_string(t.values.size() - n),
                       n > 0 ? formatNumber(sum / static_cast<double>(n), 4) : "-"});
        }
        table.print(std::cout);
    });
}

const CommandRegistration kMeasure{"", 61, addMeasureCommand};

}  // namespace

}  // namespace prosodb::cli
