// app/cli/speakers_command.cpp: `prosodb speakers CORPUS import FILE.csv` and `prosodb speakers
// CORPUS list`, the speakers' metadata (sex, age, ...) that analyse and the normalisations use.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/cli/speaker_output.h"
#include "db/corpus.h"
#include "db/session_store.h"
#include "importers/csv_table.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

// A cell as JSON: a number when it is one, the sex column as m or f where it says so.
nlohmann::json speakerCell(const std::string& column, const std::string& cell) {
    if (column == "sex" || column == "gender") {
        std::string v = cell;
        for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (v == "m" || v == "male" || v == "man") return "m";
        if (v == "f" || v == "female" || v == "woman" || v == "w") return "f";
        return cell;
    }
    std::size_t used = 0;
    try {
        const double number = std::stod(cell, &used);
        if (used == cell.size()) {
            // Whole numbers (an age) stay whole, so that they read back as written.
            if (std::floor(number) == number && std::abs(number) < 1e15)
                return static_cast<std::int64_t>(number);
            return number;
        }
    } catch (const std::exception&) {
    }
    return cell;
}

void importSpeakers(const std::string& corpusFile, const std::string& csv, bool add) {
    const importers::CsvTable table = importers::readCsvTable(csv);
    const auto nameColumn = std::find(table.columns.begin(), table.columns.end(), "speaker");
    if (nameColumn == table.columns.end())
        throw schema::Error(schema::ErrorKind::kParse, csv,
                            "the header has no column speaker (the speaker's name)");
    const std::size_t nameIndex = static_cast<std::size_t>(nameColumn - table.columns.begin());
    db::Corpus corpus = db::Corpus::open(corpusFile);
    std::map<std::string, std::string> stored;
    for (const schema::Speaker& s : corpus.sessions().speakers()) stored[s.name] = s.metadata;
    std::vector<schema::Speaker> updates;
    std::set<std::string> seen;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const std::string& name = table.rows[r][nameIndex];
        const std::string where = fmt::format("{}:{}", csv, table.lines[r]);
        if (name.empty())
            throw schema::Error(schema::ErrorKind::kParse, where, "the speaker's name is empty");
        if (!seen.insert(name).second)
            throw schema::Error(schema::ErrorKind::kParse, where,
                                fmt::format("speaker {} appears twice", name));
        nlohmann::json metadata = nlohmann::json::parse(
            stored.count(name) ? stored[name] : std::string("{}"), nullptr, false);
        if (!metadata.is_object()) metadata = nlohmann::json::object();
        // The file's columns replace the stored keys of the same name; an empty cell removes one.
        for (std::size_t c = 0; c < table.columns.size(); ++c) {
            if (c == nameIndex) continue;
            if (table.rows[r][c].empty())
                metadata.erase(table.columns[c]);
            else
                metadata[table.columns[c]] = speakerCell(table.columns[c], table.rows[r][c]);
        }
        updates.push_back({0, name, metadata.dump()});
    }
    std::size_t added = 0;
    for (const auto& u : updates) added += stored.count(u.name) == 0;
    if (added > 0 && !add) {
        for (const auto& u : updates)
            if (!stored.count(u.name))
                throw schema::Error(
                    schema::ErrorKind::kNotFound, csv,
                    fmt::format("speaker {} is not in {} (its sessions name no such speaker; "
                                "--add adds it)",
                                u.name, corpusFile));
    }
    corpus.sessions().setSpeakerMetadata(updates, add);
    std::cerr << fmt::format("set the metadata of {} {} ({} added) from {}\n", updates.size(),
                             updates.size() == 1 ? "speaker" : "speakers", added, csv);
}

void addSpeakersCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        std::string csv;
        bool add = false;
        Format format = Format::kTable;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "speakers",
        "The corpus's speakers and their metadata (sex, age, ...): analyse takes each speaker's "
        "formant ceiling and pitch range from its sex, the normalisations group by speaker");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command->require_subcommand(1);
    CLI::App* import = command->add_subcommand(
        "import",
        "Set speakers' metadata from a CSV file with a header row: a column speaker (the name "
        "its sessions give) and any others (sex m/f, age, dialect, ...); numbers are stored as "
        "numbers, an empty cell removes that key; all rows in one transaction");
    import->add_option("FILE", o->csv, "The CSV file")->required();
    import->add_flag("--add", o->add,
                     "Add speakers the corpus lacks (else a name no session gives is an error and "
                     "nothing changes)");
    import->callback([o] { importSpeakers(o->corpus, o->csv, o->add);
});
CLI::App* list = command->add_subcommand("list", "List the speakers with their metadata");
addFormatOption(*list, o->format);
list->callback([o] {
    db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
    const nlohmann::json speakers = speakersJson(corpus);
    if (o->format == Format::kJson)
        printJson(std::cout, speakers);
    else if (speakers.empty())
        std::cout << "no speakers\n";
    else
        printSpeakersTable(std::cout, speakers);
});
}  // namespace

const CommandRegistration kSpeakers{"", 22, addSpeakersCommand};

}  // namespace prosodb::cli

}  // namespace prosodb::cli
