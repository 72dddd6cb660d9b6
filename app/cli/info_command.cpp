// app/cli/info_command.cpp: `prosodb info CORPUS`, a corpus's summary.
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/cli/speaker_output.h"
#include "app/pipeline/media_check.h"
#include "db/corpus.h"
#include "db/fit_store.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/take_store.h"
#include "db/track_store.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

json summarize(db::Corpus& corpus) {
    const db::CorpusMeta meta = corpus.meta();
    json out;
    out["corpus"] = {{"name", meta.name},
                     {"uuid", meta.uuid},
                     {"created", meta.created},
                     {"tool_version", meta.toolVersion},
                     {"schema_version", meta.schemaVersion},
                     {"path", corpus.path().string()}};
    const auto bundles = corpus.sessions().bundles();
    std::map<schema::RowId, std::string> bundleNames;
    std::map<schema::RowId, int> bundlesPerSession;
    out["bundles"] = json::array();
    for (const schema::Bundle& b : bundles) {
        bundleNames[b.id] = b.sessionName + "/" + b.name;
        ++bundlesPerSession[b.sessionId];
        const pipeline::MediaStatus media = pipeline::checkMedia(corpus, b, false);
        if (!media.message.empty()) warn(media.message);
        out["bundles"].push_back({{"session", b.sessionName},
                                  {"name", b.name},
                                  {"sample_rate", b.sampleRate},
                                  {"channels", b.channels},
                                  {"samples", b.samples},
                                  {"duration", b.durationSeconds()},
                                  {"prompt", b.prompt.empty() ? json(nullptr) : json(b.prompt)},
                                  {"media",
                                   {{"path", b.media.embedded ? json(nullptr) : json(b.media.path)},
                                    {"embedded", b.media.embedded},
                                    {"format", b.media.format},
                                    {"size", b.media.size},
                                    {"sha256", b.media.sha256},
                                    {"status", pipeline::mediaStateName(media.state)}}}});
    }
    out["sessions"] = json::array();
    for (const schema::Session& s : corpus.sessions().sessions()) {
        out["sessions"].push_back(
            {{"name", s.name},
             {"speaker", s.speakerName.empty() ? json(nullptr) : json(s.speakerName)},
             {"condition", s.condition},
             {"repetition", s.repetition},
             {"bundles", bundlesPerSession[s.id]}});
    }
    out["speakers"] = speakersJson(corpus);
    out["levels"] = json::array();
    for (const db::LevelCount& l : corpus.hierarchy().itemCounts()) {
        out["levels"].push_back(
            {{"name", l.level}, {"type", schema::levelTypeName(l.type)}, {"items", l.items}});
    }
    out["tracks"] = json::array();
    for (const db::TrackSummary& t : corpus.tracks().list()) {
        out["tracks"].push_back({{"bundle", bundleNames[t.bundleId]},
                                 {"name", t.name},
                                 {"frame_rate", t.frameRate},
                                 {"frames", t.frames},
                                 {"columns", t.columns},
                                 {"unit", t.unit},
                                 {"algorithm", t.algorithm}});
    }
    out["takes"] = json::array();
    for (const db::TakeSummary& t : corpus.takes().list()) {
        out["takes"].push_back({{"id", t.id},
                                {"bundle", bundleNames[t.bundleId]},
                                {"name", t.name},
                                {"derivation", t.derivation},
                                {"frame_rate", t.frameRate},
                                {"frames", t.frames},
                                {"markers", t.markers},
                                {"audio_offset", t.audioOffset}});
    }
    out["fits"] = json::array();
    for (const db::FitSummary& f : corpus.fits().list()) {
        out["fits"].push_back({{"id", f.id},
                               {"take", f.takeId},
                               {"rig", f.rigId},
                               {"method", f.method},
                               {"frames", f.frames},
                               {"noise_floor", f.noiseFloor ? json(*f.noiseFloor) : json(nullptr)},
                               {"created", f.created}});
    }
    return out;
}

std::string cell(const json& value) {
    if (value.is_null()) return "-";
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
    if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
    if (value.is_number()) return formatNumber(value.get<double>());
    return value.dump();
}

// One table per non-empty section, with the given columns (dotted names reach into objects).
void printSection(std::ostream& out,
                  const std::string& title,
                  const json& rows,
                  const std::vector<std::string>& columns) {
    out << '\n' << title << " (" << rows.size() << ")\n";
    if (rows.empty()) return;
    std::vector<bool> numeric;
    for (const std::string& c : columns) {
        const json& first = rows.front().contains(c) ? rows.front()[c] : json();
        numeric.push_back(first.is_number());
    }
    Table table(columns, numeric);
    for (const json& row : rows) {
        std::vector<std::string> cells;
        for (const std::string& c : columns) cells.push_back(row.contains(c) ? cell(row[c]) : "-");
        table.add(std::move(cells));
    }
    table.print(out);
}

// Which detail lists the table form prints after the summary; the JSON form always has them all.
struct Lists {
    bool bundles = false;
    bool tracks = false;
    bool takes = false;
    bool fits = false;
};

// Rows grouped by one column's value, in first-seen order: that value, how many rows, and the
// sum of an integer column (none when `sumColumn` is empty).
json groupRows(const json& rows,
               const std::string& keyColumn,
               const std::string& sumColumn,
               const std::vector<std::string>& sameColumns) {
    json groups = json::array();
    std::map<std::string, std::size_t> index;
    for (const json& row : rows) {
        const std::string key = cell(row[keyColumn]);
        auto [it, added] = index.try_emplace(key, groups.size());
        if (added) {
            json g = {{keyColumn, row[keyColumn]}, {"count", 0}};
            if (!sumColumn.empty()) g[sumColumn] = 0;
            for (const std::string& c : sameColumns) g[c] = row[c];
            groups.push_back(g);
        }
        json& g = groups[it->second];
        g["count"] = g["count"].get<std::int64_t>() + 1;
        if (!sumColumn.empty())
            g[sumColumn] = g[sumColumn].get<std::int64_t>() + row[sumColumn].get<std::int64_t>();
        // A column whose value differs within the group shows "mixed" rather than the first value.
        for (const std::string& c : sameColumns)
            if (g[c] != row[c]) g[c] = "mixed";
    }
    return groups;
}

void printTable(std::ostream& out, const json& summary, const Lists& lists) {
    const json& c = summary["corpus"];
    out << "corpus " << cell(c["name"]) << " (" << cell(c["path"]) << ")\n"
        << "uuid " << cell(c["uuid"]) << ", created " << cell(c["created"]) << " by prosodb "
        << cell(c["tool_version"]) << ", schema version " << cell(c["schema_version"]) << '\n';

    // Per session: its bundles' count and duration, and the takes and fits made of them.
    std::map<std::string, std::string> sessionOfBundle;
    std::map<std::string, double> secondsPerSession;
    for (const json& b : summary["bundles"]) {
        const std::string name =
            b["session"].get<std::string>() + "/" + b["name"].get<std::string>();
        sessionOfBundle[name] = b["session"];
        secondsPerSession[b["session"]] += b["duration"].get<double>();
    }
    std::map<std::string, int> takesPerSession;
    std::map<std::int64_t, std::string> sessionOfTake;
    for (const json& t : summary["takes"]) {
        const std::string& session = sessionOfBundle[t["bundle"].get<std::string>()];
        ++takesPerSession[session];
        sessionOfTake[t["id"].get<std::int64_t>()] = session;
    }
    std::map<std::string, int> fitsPerSession;
    for (const json& f : summary["fits"])
        ++fitsPerSession[sessionOfTake[f["take"].get<std::int64_t>()]];
    json sessions = json::array();
    for (json s : summary["sessions"]) {
        const std::string name = s["name"];
        s["duration"] = secondsPerSession[name];
        s["takes"] = takesPerSession[name];
        s["fits"] = fitsPerSession[name];
        sessions.push_back(s);
    }
    printSection(
        out, "sessions", sessions,
        {"name", "speaker", "condition", "repetition", "bundles", "duration", "takes", "fits"});
    out << "\nspeakers (" << summary["speakers"].size() << ")\n";
    if (!summary["speakers"].empty()) printSpeakersTable(out, summary["speakers"]);
    printSection(out, "levels", summary["levels"], {"name", "type", "items"});
    if (!lists.tracks) {
        printSection(out, "tracks by name",
                     groupRows(summary["tracks"], "name", "",
                               {"frame_rate", "columns", "unit", "algorithm"}),
                     {"name", "count", "frame_rate", "columns", "unit", "algorithm"});
    }
    if (!lists.takes) {
        printSection(out, "takes by derivation",
                     groupRows(summary["takes"], "derivation", "frames", {"frame_rate", "markers"}),
                     {"derivation", "count", "frames", "frame_rate", "markers"});
    }
    if (!lists.fits) {
        printSection(out, "fits by method", groupRows(summary["fits"], "method", "frames", {"rig"}),
                     {"method", "count", "frames", "rig"});
    }
    if (lists.bundles) {
        json bundles = json::array();
        for (json b : summary["bundles"]) {
            b["media"] =
                b["media"]["embedded"].get<bool>() ? json("(embedded)") : b["media"]["path"];
            bundles.push_back(b);
        }
        printSection(out, "bundles", bundles,
                     {"session", "name", "sample_rate", "channels", "samples", "duration", "media",
                      "prompt"});
    }
    if (lists.tracks) {
        printSection(out, "tracks", summary["tracks"],
                     {"bundle", "name", "frame_rate", "frames", "columns", "unit", "algorithm"});
    }
    if (lists.takes) {
        printSection(out, "takes", summary["takes"],
                     {"id", "bundle", "name", "derivation", "frame_rate", "frames", "markers"});
    }
    if (lists.fits) {
        printSection(out, "fits", summary["fits"],
                     {"id", "take", "rig", "method", "frames", "noise_floor"});
    }
    std::vector<std::string> unlisted;
    if (!lists.bundles) unlisted.push_back("--bundles");
    if (!lists.tracks) unlisted.push_back("--tracks");
    if (!lists.takes) unlisted.push_back("--takes");
    if (!lists.fits) unlisted.push_back("--fits");
    if (!unlisted.empty()) {
        out << "\n(" << fmt::format("{}", fmt::join(unlisted, ", "))
            << " or --all list them one by one)\n";
    }
}

void addInfoCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        Format format = Format::kTable;
        Lists lists;
        bool all = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "info",
        "Summarise a corpus: sessions (bundles, duration, takes, fits), levels with item counts, "
        "tracks, takes and fits by kind; --bundles, --tracks, --takes, --fits or --all list them");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    addFormatOption(*command, options->format);
    command->add_flag("--bundles", options->lists.bundles,
                      "List every bundle (session, rate, channels, duration, media)");
    command->add_flag("--tracks", options->lists.tracks, "List every track of every bundle");
    command->add_flag("--takes", options->lists.takes, "List every motion-capture take");
    command->add_flag("--fits", options->lists.fits, "List every fit");
    command->add_flag("--all", options->all,
                      "List bundles, tracks, takes and fits (the JSON form always does)");
    command->callback([options] {
        if (options->all) options->lists = {true, true, true, true};
        db::Corpus corpus = db::Corpus::open(options->corpus, db::OpenMode::kReadOnly);
        const json summary = summarize(corpus);
        if (options->format == Format::kJson) {
            printJson(std::cout, summary);
        } else {
            printTable(std::cout, summary, options->lists);
        }
    });
}

const CommandRegistration kInfo{"", 30, addInfoCommand};

}  // namespace

}  // namespace prosodb::cli
