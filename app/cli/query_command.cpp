// app/cli/query_command.cpp: `prosodb query CORPUS 'EQL'`, EMU's query language over a corpus.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/result_output.h"
#include "app/cli/speaker_where_option.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"

namespace prosodb::cli {

namespace {

void addQueryCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::string eql;
        ResultFormat format = ResultFormat::kTable;
        std::string session;
        std::string bundle;
        std::vector<std::string> speakerWhere;
        std::string timeRef;
        bool noTimes = false;
        bool explain = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "query",
        "Run an EQL2 query (EMU's query language, with emuR's semantics) and print the hits in "
        "emuR's columns and order: labels, start, end (ms), session, bundle, item ids, level, "
        "attribute, seq_idx, type, sample_start, sample_end, sample_rate");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command
        ->add_option("EQL", options->eql,
                     "The query, e.g. 'Phonetic == n', '[Syllable == S ^ #Phonetic == s]', "
                     "'Num(Word, Syllable) >= 2'")
        ->required();
    addResultFormatOption(*command, options->format);
    command->add_option("--session", options->session,
                        "Only sessions whose name matches this regular expression");
    command->add_option("--bundle", options->bundle,
                        "Only bundles whose name matches this regular expression");
    addSpeakerWhereOption(*command, options->speakerWhere);
    command->add_option(
        "--time-ref", options->timeRef,
        "The SEGMENT level ITEM-level times come from, when an ITEM level dominates several "
        "(emuR's timeRefSegmentLevel)");
    command->add_flag("--no-times", options->noTimes,
                      "Leave ITEM-level rows without times (faster)");
    command->add_flag("--explain", options->explain, "Print the generated SQL on stderr");
    command->callback([options] {
        const auto speakers = speakerConditions(options->speakerWhere);
        db::eql::QueryEngine engine(options->corpus);
        db::eql::QueryOptions query;
        query.sessionPattern = options->session;
        query.bundlePattern = options->bundle;
        if (!options->timeRef.empty()) query.timeRefLevel = options->timeRef;
        query.calcTimes = !options->noTimes;
        db::eql::ResultList rows = engine.query(options->eql, query);
        if (options->explain) std::cerr << engine.lastSql() << '\n';
        if (!speakers.empty()) {
            db::Corpus corpus = db::Corpus::open(options->corpus, db::OpenMode::kReadOnly);
            analysis::keepSpeakersWhere(corpus, speakers, rows);
        }
        printResults(std::cout, rows, options->format);
    });
}

const CommandRegistration kQuery{"", 60, addQueryCommand};

}  // namespace

}  // namespace prosodb::cli
