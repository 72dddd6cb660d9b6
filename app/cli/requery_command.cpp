// app/cli/requery_command.cpp: `prosodb requery CORPUS 'EQL' --seq ... | --hier LEVEL`.
#include <iostream>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "app/cli/commands.h"
#include "app/cli/result_output.h"
#include "db/eql/query_engine.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

// "OFFSET" or "OFFSET,LENGTH" as integers.
std::pair<std::int64_t, std::int64_t> parseSeq(const std::string& text) {
    const std::size_t comma = text.find(',');
    try {
        std::size_t used = 0;
        const std::string first = text.substr(0, comma);
        const std::int64_t offset = std::stoll(first, &used);
        if (used != first.size()) throw std::invalid_argument(text);
        std::int64_t length = 1;
        if (comma != std::string::npos) {
            const std::string second = text.substr(comma + 1);
            length = std::stoll(second, &used);
            if (used != second.size()) throw std::invalid_argument(text);
        }
        return {offset, length};
    } catch (const std::logic_error&) {
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, "--seq",
            "'" + text + "' is not OFFSET or OFFSET,LENGTH (whole numbers, e.g. -1 or -2,5)");
    }
}

void addRequeryCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::string eql;
        ResultFormat format = ResultFormat::kTable;
        std::string seq;
        std::string from = "start";
        bool ignoreOutOfBounds = false;
        std::string hier;
        bool noCollapse = false;
        std::string session;
        std::string bundle;
        std::string timeRef;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "requery",
        "Run an EQL2 query, then move each hit along its level (--seq, emuR's requery_seq) or to "
        "another level of the hierarchy (--hier, requery_hier): one output row per hit");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("EQL", options->eql, "The query whose hits are requeried")->required();
    auto* seq = command->add_option(
        "--seq", options->seq,
        "OFFSET[,LENGTH]: LENGTH (default 1) items starting OFFSET items from the "
        "hit's first (or, with --from end, last) item");
    command->add_option("--from", options->from, "Where --seq counts from: start or end")
        ->check(CLI::IsMember({"start", "end"}))
        ->needs(seq);
    command
        ->add_flag("--ignore-out-of-bounds", options->ignoreOutOfBounds,
                   "Give NA rows instead of failing where --seq leaves the bundle's level")
        ->needs(seq);
    auto* hier = command->add_option("--hier", options->hier,
                                     "The level (or attribute) to move each hit to");
    command
        ->add_flag("--no-collapse", options->noCollapse,
                   "With --hier, one row per linked item instead of one a->b->c row per hit")
        ->needs(hier);
    seq->excludes(hier);
    hier->excludes(seq);
    addResultFormatOption(*command, options->format);
    command->add_option("--session", options->session,
                        "Only sessions whose name matches this regular expression");
    command->add_option("--bundle", options->bundle,
                        "Only bundles whose name matches this regular expression");
    command->add_option("--time-ref", options->timeRef,
                        "The SEGMENT level ITEM-level times come from");
    command->callback([options] {
        if (options->seq.empty() && options->hier.empty()) {
            throw CLI::RequiredError("--seq or --hier");
        }
        db::eql::QueryEngine engine(options->corpus);
        db::eql::QueryOptions query;
        query.sessionPattern = options->session;
        query.bundlePattern = options->bundle;
        if (!options->timeRef.empty()) query.timeRefLevel = options->timeRef;
        const db::eql::ResultList hits = engine.query(options->eql, query);
        db::eql::ResultList rows;
        if (!options->seq.empty()) {
            db::eql::SeqRequery how;
            std::tie(how.offset, how.length) = parseSeq(options->seq);
            how.fromEnd = options->from == "end";
            how.ignoreOutOfBounds = options->ignoreOutOfBounds;
            rows = engine.requerySeq(hits, how);
        } else {
            db::eql::HierRequery how;
            how.level = options->hier;
            how.collapse = !options->noCollapse;
            if (!options->timeRef.empty()) how.timeRefLevel = options->timeRef;
            rows = engine.requeryHier(hits, how);
        }
        printResults(std::cout, rows, options->format);
    });
}

const CommandRegistration kRequery{"", 61, addRequeryCommand};

}  // namespace

}  // namespace prosodb::cli
