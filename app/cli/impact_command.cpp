// app/cli/impact_command.cpp: `prosodb impact CORPUS 'EQL'`, the 19 parameters ranked by the marker
// movement each causes over the hits.
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/analysis/parameter_impact.h"
#include "app/cli/commands.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/cli/result_output.h"

namespace prosodb::cli {

namespace {

constexpr const char* kMethodId = "ablation-about-mean";

nlohmann::json impactNumber(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

void addImpactCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::string query;
        std::string fit;
        std::string session;
        std::string bundle;
        ResultFormat format = ResultFormat::kTable;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("impact",
                                           "Rank the 19 rig parameters by their contribution to "
                                           "the movement over the hits of a query (the thesis's "
                                           "Figures 4.8 and 4.9): per parameter the RMS marker "
                                           "displacement (mm) between the fitted pose and the pose "
                                           "with that parameter held at its mean, its rank "
                                           "overall, within each hit label, and the average rank");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command->add_option("QUERY", o->query, "EQL query, e.g. 'Word == about | become | judgment'")
        ->required();
    command->add_option(
        "--fit", o->fit,
        "Which fit of each bundle: its latest (default), a method (lm, grid) or a fit id");
    command->add_option("--session", o->session,
                        "Only sessions whose name matches this regular expression");
    command->add_option("--bundle", o->bundle,
                        "Only bundles whose name matches this regular expression");
    addResultFormatOption(*command, o->format);
    command->callback([o] {
        analysis::ParameterImpactOptions options;
        options.fit = o->fit;
        options.query.sessionPattern = o->session;
        options.query.bundlePattern = o->bundle;
        const analysis::ParameterImpact r = analysis::parameterImpact(o->corpus, o->query, options);
        if (r.hitsWithoutFit > 0)
            warn(fmt::format("{} hits are in bundles without a fit and were left out",
                             r.hitsWithoutFit));
        const bool perLabel = r.labels.size() > 1;
        if (o->format == ResultFormat::kJson) {
            nlohmann::json j{{"method", kMethodId},
                             {"method_description", r.method},
                             {"query", r.query},
                             {"hits", r.hits},
                             {"hits_without_fit", r.hitsWithoutFit},
                             {"frames", r.frames},
                             {"markers", r.markers},
                             {"labels", r.labels}};
            nlohmann::json params = nlohmann::json::array();
            for (const auto& e : r.parameters) {
                params.push_back({{"k", e.parameter},
                                  {"name", e.name},
                                  {"impact_mm", impactNumber(e.impactMm)},
                                  {"share_percent", impactNumber(e.sharePercent)},
                                  {"rank", e.rank},
                                  {"label_ranks", e.labelRanks},
                                  {"average_rank", e.averageRank},
                                  {"mean", impactNumber(e.values.mean)},
                                  {"sd", impactNumber(e.values.sd)},
                                  {"min", impactNumber(e.min)},
                                  {"max", impactNumber(e.max)}});
            }
            j["parameters"] = params;
            printJson(std::cout, j);
            return;
        }
        std::vector<std::string> header{"rank", "k",  "parameter", "impact_mm", "share_percent",
                                        "mean", "sd", "min",       "max"};
        if (perLabel) {
            for (const auto& l : r.labels) header.push_back("rank_" + l);
            header.emplace_back("average_rank");
        }
        std::vector<std::vector<std::string>> rows;
        for (const auto& e : r.parameters) {
            std::vector<std::string> row{formatNumber(e.rank, 2),
                                         std::to_string(e.parameter),
                                         e.name,
                                         formatNumber(e.impactMm, 4),
                                         formatNumber(e.sharePercent, 2),
                                         formatNumber(e.values.mean, 4),
                                         formatNumber(e.values.sd, 4),
                                         formatNumber(e.min, 4),
                                         formatNumber(e.max, 4)};
            if (perLabel) {
                for (double v : e.labelRanks) row.push_back(formatNumber(v, 2));
                row.push_back(formatNumber(e.averageRank, 2));
            }
            rows.push_back(std::move(row));
        }
        if (o->format == ResultFormat::kTable) {
            std::cout << "method: " << r.method << "\n"
                      << fmt::format("{} hits, {} frames, {} markers\n", r.hits, r.frames,
                                     r.markers);
            std::vector<bool> numeric(header.size(), true);
            numeric[2] = false;
            Table table(header, numeric);
            for (auto& row : rows) table.add(row);
            table.print(std::cout);
            return;
        }
        const Delimited kind = o->format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
        header.insert(header.begin(), "method");
        writeDelimitedLine(std::cout, header, kind);
        for (auto& row : rows) {
            row.insert(row.begin(), kMethodId);
            writeDelimitedLine(std::cout, row, kind);
        }
    });
}

const CommandRegistration kImpact{"", 66, addImpactCommand};

}  // namespace

}  // namespace prosodb::cli
