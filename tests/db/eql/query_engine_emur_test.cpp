// tests/db/eql/query_engine_emur_test.cpp: every case of tests/fixtures/emur_ae_queries (queries,
// sequences, dominance with sequences on either side, nested, with '#', requery_seq and
// requery_hier of such results) on ae, compared with emuR's answers column by column and row by
// row.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "tests/db/eql/ae_fixture.h"
#include "tests/support/cli_runner.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;

using db::eql::HierRequery;
using db::eql::ResultList;
using db::eql::ResultRow;
using db::eql::SeqRequery;

const fs::path kCases = fs::path(PROSODB_FIXTURES) / "emur_ae_queries";

// emuR's times are doubles written with 15 significant digits: a few ulps of a value in ms.
constexpr double kTimeToleranceMs = 1e-9;

// ae's UUID, which emuR writes in every row; prosodb's rows have no db_uuid column.
constexpr const char* kAeUuid = "0fc618dc-8980-414d-8c7a-144a649ce199";

struct Case {
    std::string name;
    std::string query;
    std::string
        requery;  // Empty, "seq:OFFSET,LENGTH,START|END,TRUE|FALSE" or "hier:LEVEL,TRUE|FALSE".
};

// gtest names each case's test by this (else by the object's bytes, which change from build to
// build).
void PrintTo(const Case& c, std::ostream* out) {
    *out << c.name;
}

std::vector<std::string> split(const std::string& text, char by) {
    std::vector<std::string> out;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, by)) out.push_back(part);
    if (!text.empty() && text.back() == by) out.emplace_back();
    return out;
}

std::vector<Case> readCases() {
    std::ifstream in(kCases / "cases.tsv");
    std::vector<Case> cases;
    std::string line;
    std::getline(in, line);  // The header.
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::vector<std::string> f = split(line, '\t');
        f.resize(3);
        cases.push_back({f[0], f[1], f[2]});
    }
    return cases;
}

// One CSV line as R's write.csv writes it: strings quoted (a quote doubled), numbers and NA bare.
// A cell that was quoted is kept with a leading '"' so that the string "NA" and NA differ.
std::vector<std::string> csvCells(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    bool inQuotes = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (inQuotes) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                inQuotes = false;
            } else {
                cell += c;
            }
        } else if (c == '"') {
            inQuotes = quoted = true;
        } else if (c == ',') {
            cells.push_back(quoted ? '"' + cell : cell);
            cell.clear();
            quoted = false;
        } else {
            cell += c;
        }
    }
    cells.push_back(quoted ? '"' + cell : cell);
    return cells;
}

using Row = std::map<std::string, std::string>;

std::vector<Row> readEmuR(const std::string& name) {
    std::ifstream in(kCases / (name + ".csv"));
    std::string line;
    std::vector<Row> rows;
    if (!std::getline(in, line)) return rows;
    std::vector<std::string> header = csvCells(line);
    for (std::string& h : header) h = h.substr(1);
    while (std::getline(in, line)) {
        const std::vector<std::string> cells = csvCells(line);
        Row row;
        for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i)
            row[header[i]] = cells[i];
        rows.push_back(row);
    }
    return rows;
}

// prosodb's row in the same form: strings with the leading '"', numbers bare, NA for none. An NA
// row (requery with nothing to point at) is NA in every column, as emuR writes it.
Row prosodbRow(const ResultRow& r) {
    Row row;
    auto text = [](const std::string& s) { return '"' + s; };
    auto number = [](const std::optional<double>& v) {
        return v ? fmt::format("{}", *v) : std::string("NA");
    };
    auto integer = [](const std::optional<std::int64_t>& v) {
        return v ? std::to_string(*v) : std::string("NA");
    };
    if (r.missing) {
        for (const std::string& c : db::eql::resultColumns()) row[c] = "NA";
        return row;
    }
    row["labels"] = text(r.labels);
    row["start"] = number(r.startMs);
    row["end"] = number(r.endMs);
    row["session"] = text(r.session);
    row["bundle"] = text(r.bundle);
    row["start_item_id"] = std::to_string(r.startItemId);
    row["end_item_id"] = std::to_string(r.endItemId);
    row["level"] = text(r.level);
    row["attribute"] = text(r.attribute);
    row["start_item_seq_idx"] = std::to_string(r.startItemSeqIdx);
    row["end_item_seq_idx"] = std::to_string(r.endItemSeqIdx);
    row["type"] = text(r.type);
    row["sample_start"] = integer(r.sampleStart);
    row["sample_end"] = integer(r.sampleEnd);
    row["sample_rate"] = fmt::format("{}", r.sampleRate);
    return row;
}

bool sameCell(const std::string& column, const std::string& emur, const std::string& ours) {
    if (emur == ours) return true;
    const bool numeric = column == "start" || column == "end" || column == "sample_rate";
    if (!numeric || emur == "NA" || ours == "NA") return false;
    return std::abs(std::stod(emur) - std::stod(ours)) <= kTimeToleranceMs;
}

class EqlEmuRTest : public EqlAeFixture, public ::testing::WithParamInterface<Case> {
protected:
    ResultList answer(const Case& c) {
        ResultList rows = q(c.query);
        if (c.requery.empty()) return rows;
        const std::vector<std::string> args = split(c.requery.substr(c.requery.find(':') + 1), ',');
        if (c.requery.rfind("seq:", 0) == 0) {
            SeqRequery how;
            how.offset = std::stoll(args.at(0));
            how.length = std::stoll(args.at(1));
            how.fromEnd = args.at(2) == "END";
            how.ignoreOutOfBounds = args.at(3) == "TRUE";
            return engine->requerySeq(rows, how);
        }
        HierRequery how;
        how.level = args.at(0);
        how.collapse = args.at(1) == "TRUE";
        return engine->requeryHier(rows, how);
    }
};

// emuR lists the hits of a label group in the order of the group's labels; prosodb (as its
// docs say) by session, bundle and place. Everything else comes in the same order.
void toProsodbOrder(std::vector<Row>& rows) {
    auto key = [](const Row& r) {
        return std::make_tuple(r.at("session"), r.at("bundle"),
                               std::stoll(r.at("start_item_seq_idx")),
                               std::stoll(r.at("end_item_seq_idx")));
    };
    std::stable_sort(rows.begin(), rows.end(),
                     [&](const Row& a, const Row& b) { return key(a) < key(b); });
}

TEST_P(EqlEmuRTest, EveryColumnOfEveryRowIsEmuRs) {
    const Case& c = GetParam();
    std::vector<Row> emur = readEmuR(c.name);
    if (c.name == "plain_phoneme_vowel_group") {
        const std::vector<Row> asGiven = emur;
        toProsodbOrder(emur);
        EXPECT_NE(asGiven, emur) << "emuR's order of a label group's hits was expected to differ";
    }
    const ResultList ours = answer(c);
    ASSERT_EQ(ours.size(), emur.size()) << c.query << " " << c.requery;
    for (std::size_t i = 0; i < emur.size(); ++i) {
        const Row mine = prosodbRow(ours[i]);
        const std::string uuid = emur[i].at("db_uuid");
        EXPECT_TRUE(uuid == "NA" || uuid == std::string("\"") + kAeUuid) << uuid;
        for (const std::string& column : db::eql::resultColumns()) {
            EXPECT_TRUE(sameCell(column, emur[i].at(column), mine.at(column)))
                << c.name << " row " << i + 1 << " column " << column << ": emuR "
                << emur[i].at(column) << ", prosodb " << mine.at(column);
        }
    }
}

// The same through `prosodb query` and `prosodb requery --format csv`, which emuR-style scripts
// read.
TEST_P(EqlEmuRTest, CliCsvIsEmuRs) {
    const Case& c = GetParam();
    std::vector<Row> emur = readEmuR(c.name);
    if (c.name == "plain_phoneme_vowel_group") toProsodbOrder(emur);
    std::vector<std::string> args{c.requery.empty() ? "query" : "requery", s_corpus.string(),
                                  c.query};
    if (!c.requery.empty()) {
        const std::vector<std::string> a = split(c.requery.substr(c.requery.find(':') + 1), ',');
        if (c.requery.rfind("seq:", 0) == 0) {
            args.insert(args.end(), {"--seq", a.at(0) + "," + a.at(1), "--from",
                                     a.at(2) == "END" ? "end" : "start"});
            if (a.at(3) == "TRUE") args.emplace_back("--ignore-out-of-bounds");
        } else {
            args.insert(args.end(), {"--hier", a.at(0)});
            if (a.at(1) == "FALSE") args.emplace_back("--no-collapse");
        }
    }
    args.insert(args.end(), {"--format", "csv"});
    const auto r = testing::runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> lines = split(r.out, '\n');
    while (!lines.empty() && lines.back().empty()) lines.pop_back();
    ASSERT_EQ(lines.size(), emur.size() + 1) << r.out;
    const std::vector<std::string> header = csvCells(lines[0]);
    for (std::size_t i = 0; i < emur.size(); ++i) {
        const std::vector<std::string> cells = csvCells(lines[i + 1]);
        ASSERT_EQ(cells.size(), header.size()) << lines[i + 1];
        for (std::size_t k = 0; k < header.size(); ++k) {
            // The CLI quotes only where CSV needs it; emuR's cells lose their quote mark here.
            std::string theirs = emur[i].at(header[k]);
            if (!theirs.empty() && theirs[0] == '"') theirs.erase(0, 1);
            std::string ours = cells[k];
            if (!ours.empty() && ours[0] == '"') ours.erase(0, 1);
            EXPECT_TRUE(sameCell(header[k], theirs, ours))
                << c.name << " row " << i + 1 << " column " << header[k] << ": emuR " << theirs
                << ", prosodb " << ours;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EmuRAe,
                         EqlEmuRTest,
                         ::testing::ValuesIn(readCases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                             return param.param.name;
                         });

}  // namespace
}  // namespace prosodb
