// app/cli/review_command.cpp: `prosodb review CORPUS`, the aligner's least confident boundaries
// first, for a person to check.
#include <iostream>
#include <memory>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/cli/result_output.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

void printReview(const std::vector<db::ReviewBoundary>& rows, ResultFormat format) {
    const std::vector<std::string> header{"session", "bundle", "level",  "item",
                                          "label",   "time",   "sample", "confidence"};
    const auto cells = [](const db::ReviewBoundary& r) {
        return std::vector<std::string>{r.session,
                                        r.bundle,
                                        r.level,
                                        std::to_string(r.localId),
                                        r.label,
                                        dataNumber(static_cast<double>(r.sample) / r.sampleRate),
                                        std::to_string(r.sample),
                                        dataNumber(r.confidence)};
    };
    if (format == ResultFormat::kJson) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& r : rows) {
            out.push_back({{"session", r.session},
                           {"bundle", r.bundle},
                           {"level", r.level},
                           {"item", r.localId},
                           {"label", r.label},
                           {"time", static_cast<double>(r.sample) / r.sampleRate},
                           {"sample", r.sample},
                           {"confidence", r.confidence}});
        }
        printJson(std::cout, out);
    } else if (format == ResultFormat::kTable) {
        Table table(header, {false, false, false, true, false, true, true, true});
        for (const auto& r : rows) {
            std::vector<std::string> row = cells(r);
            row[5] = fmt::format("{:.3f}", static_cast<double>(r.sample) / r.sampleRate);
            row[7] = fmt::format("{:.3f}", r.confidence);
            table.add(std::move(row));
        }
        table.print(std::cout);
    } else {
        const Delimited kind = format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
        writeDelimitedLine(std::cout, header, kind);
        for (const auto& r : rows) writeDelimitedLine(std::cout, cells(r), kind);
    }
}

void addReviewCommand(CLI::App& app) {
    struct Options {
        std::string corpus, bundle;
        std::size_t limit = 20;
        ResultFormat format = ResultFormat::kTable;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "review",
        "List the boundaries an aligner placed, least confident first (bundle, level, item, "
        "time in seconds, confidence 0-1), for checking in the studio; a boundary moved by hand "
        "leaves the list");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command->add_option("--bundle", o->bundle,
                        "Only bundles whose session/name matches this regular expression");
    command->add_option("--limit", o->limit, "Boundaries listed at most; 0 lists all")
        ->default_str("20");
    addResultFormatOption(*command, o->format);
    command->callback([o] {
        std::optional<std::regex> pattern;
        if (!o->bundle.empty()) {
            try {
                pattern.emplace(o->bundle);
            } catch (const std::regex_error& e) {
                throw schema::Error(schema::ErrorKind::kInvalidArgument, "--bundle " + o->bundle,
                                    fmt::format("is not a regular expression: {}", e.what()));
            }
        }
        db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
        std::vector<db::ReviewBoundary> rows;
        for (db::ReviewBoundary& r :
             corpus.hierarchy().leastConfident(std::nullopt, pattern ? 0 : o->limit)) {
            if (pattern && !std::regex_search(r.session + "/" + r.bundle, *pattern)) continue;
            rows.push_back(std::move(r));
            if (o->limit != 0 && rows.size() == o->limit) break;
        }
        if (rows.empty()) std::cerr << "no boundaries with an aligner's confidence\n";
        printReview(rows, o->format);
    });
}

const CommandRegistration kReview{"", 53, addReviewCommand};

}  // namespace

}  // namespace prosodb::cli
