// app/cli/info_command.cpp: `prosodb info CORPUS`, a corpus's summary.
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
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
        out["sessions"].push_back({{"name", s.name},
                                   {"speaker", s.speakerName.empty() ? json(nullptr) : json(s.speakerName)},
                                   {"condition", s.condition},
                                   {"repetition", s.repetition},
                                   {"bundles", bundlesPerSession[s.id]}});
    }
    out["levels"] = json::array();
    for (const db::LevelCount& l : corpus.hierarchy().itemCounts()) {
        out["levels"].push_back({{"name", l.level}, {"type", schema::levelTypeName(l.type)}, {"items", l.items}});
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
void printSection(std::ostream& out, const std::string& title, const json& rows,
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

void printTable(std::ostream& out, const json& summary) {
    const json& c = summary["corpus"];
    out << "corpus " << cell(c["name"]) << " (" << cell(c["path"]) << ")\n"
        << "uuid " << cell(c["uuid"]) << ", created " << cell(c["created"]) << " by prosodb "
        << cell(c["tool_version"]) << ", schema version " << cell(c["schema_version"]) << '\n';
    printSection(out, "sessions", summary["sessions"], {"name", "speaker", "condition", "repetition", "bundles"});
    json bundles = json::array();
    for (json b : summary["bundles"]) {
        b["media"] = b["media"]["embedded"].get<bool>() ? json("(embedded)") : b["media"]["path"];
        bundles.push_back(b);
    }
    printSection(out, "bundles", bundles, {"session", "name", "sample_rate", "channels", "samples", "duration", "media"});
    printSection(out, "levels", summary["levels"], {"name", "type", "items"});
    printSection(out, "tracks", summary["tracks"], {"bundle", "name", "frame_rate", "frames", "columns", "unit", "algorithm"});
    printSection(out, "takes", summary["takes"], {"id", "bundle", "name", "derivation", "frame_rate", "frames", "markers"});
    printSection(out, "fits", summary["fits"], {"id", "take", "rig", "method", "frames", "noise_floor"});
}

void addInfoCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        Format format = Format::kTable;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "info", "Summarise a corpus: sessions, bundles (rate, channels, duration), levels with item "
                "counts, tracks, takes and fits");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    addFormatOption(*command, options->format);
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus, db::OpenMode::kReadOnly);
        const json summary = summarize(corpus);
        if (options->format == Format::kJson) {
            printJson(std::cout, summary);
        } else {
            printTable(std::cout, summary);
        }
    });
}

const CommandRegistration kInfo{"", 30, addInfoCommand};

}  // namespace

}  // namespace prosodb::cli
