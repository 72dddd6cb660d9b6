// app/cli/result_output.cpp: EQL result lists as text.
#include "app/cli/result_output.h"

#include <ostream>

#include <nlohmann/json.hpp>

#include "app/cli/delimited_output.h"
#include "app/cli/output.h"

namespace prosodb::cli {

namespace {

std::string optionalNumber(const std::optional<double>& v) {
    return v ? formatNumber(*v) : "NA";
}
std::string optionalInt(const std::optional<std::int64_t>& v) {
    return v ? std::to_string(*v) : "NA";
}

}  // namespace

void addResultFormatOption(CLI::App& command, ResultFormat& format) {
    const std::map<std::string, ResultFormat> names{{"table", ResultFormat::kTable},
                                                    {"csv", ResultFormat::kCsv},
                                                    {"tsv", ResultFormat::kTsv},
                                                    {"json", ResultFormat::kJson}};
    command.add_option("--format", format, "Output format: table, csv, tsv or json")
        ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
        ->default_str("table");
}

std::vector<std::string> resultCells(const db::eql::ResultRow& r) {
    // emuR writes NA in every column of a requery row with nothing to point at.
    if (r.missing) return std::vector<std::string>(db::eql::resultColumns().size(), "NA");
    return {r.labels,
            optionalNumber(r.startMs),
            optionalNumber(r.endMs),
            r.session,
            r.bundle,
            std::to_string(r.startItemId),
            std::to_string(r.endItemId),
            r.level,
            r.attribute,
            std::to_string(r.startItemSeqIdx),
            std::to_string(r.endItemSeqIdx),
            r.type,
            optionalInt(r.sampleStart),
            optionalInt(r.sampleEnd),
            formatNumber(r.sampleRate)};
}

void printResults(std::ostream& out, const db::eql::ResultList& rows, ResultFormat format) {
    const std::vector<std::string>& columns = db::eql::resultColumns();
    switch (format) {
        case ResultFormat::kJson: {
            // ordered_json keeps emuR's column order.
            using json = nlohmann::ordered_json;
            json all = json::array();
            for (const db::eql::ResultRow& r : rows) {
                auto opt = [&](auto v) { return r.missing || !v ? json(nullptr) : json(*v); };
                auto val = [&](auto v) { return r.missing ? json(nullptr) : json(v); };
                all.push_back({{"labels", val(r.labels)},
                               {"start", opt(r.startMs)},
                               {"end", opt(r.endMs)},
                               {"session", val(r.session)},
                               {"bundle", val(r.bundle)},
                               {"start_item_id", val(r.startItemId)},
                               {"end_item_id", val(r.endItemId)},
                               {"level", val(r.level)},
                               {"attribute", val(r.attribute)},
                               {"start_item_seq_idx", val(r.startItemSeqIdx)},
                               {"end_item_seq_idx", val(r.endItemSeqIdx)},
                               {"type", val(r.type)},
                               {"sample_start", opt(r.sampleStart)},
                               {"sample_end", opt(r.sampleEnd)},
                               {"sample_rate", val(r.sampleRate)}});
            }
            out << all.dump(2) << '\n';
            return;
        }
        case ResultFormat::kCsv:
        case ResultFormat::kTsv: {
            const Delimited kind = format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
            writeDelimitedLine(out, columns, kind);
            for (const db::eql::ResultRow& r : rows) writeDelimitedLine(out, resultCells(r), kind);
            return;
        }
        case ResultFormat::kTable: {
            Table table(columns, {false, true, true, false, false, true, true, false, false, true,
                                  true, false, true, true, true});
            for (const db::eql::ResultRow& r : rows) table.add(resultCells(r));
            table.print(out);
            return;
        }
    }
}

}  // namespace prosodb::cli
