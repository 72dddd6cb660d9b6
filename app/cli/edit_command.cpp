// app/cli/edit_command.cpp: `prosodb edit CORPUS move-boundary|move-event|set-label|split|merge|
// add-event|delete-event|track|undo|redo|log`.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/import_mocap.h"
#include "db/annotation_editor.h"
#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/session_store.h"
#include "db/track_editor.h"
#include "schema/error.h"
#include "schema/time.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;
using schema::Error;
using schema::ErrorKind;

struct EditOptions {
    std::string corpus;
    std::string user;
    std::string session;
    std::string bundle;
    std::string level;
    std::int64_t item = -1;
    std::string side = "end";
    std::optional<std::int64_t> toSample;
    std::optional<double> toSeconds;
    std::string attribute;
    std::string label;
    std::optional<std::string> mergedLabel;
    std::size_t limit = 50;
    Format format = Format::kTable;
    // edit track:
    std::string trackBundle;  // "session/bundle" or "bundle".
    std::string track;
    std::string deleteRange;  // "FROM-TO" seconds.
    std::string setPoint;     // "TIME=VALUE".
    std::optional<int> column;
    std::optional<int> formant;
};

std::string defaultUser() {
    const char* user = std::getenv("USER");
    return user && *user ? user : "prosodb";
}

void addLevelOptions(CLI::App& command, EditOptions& o) {
    command.add_option("--bundle", o.bundle, "Bundle name")->required();
    command.add_option("--session", o.session,
                       "Session of the bundle, when its name is in several");
    command.add_option("--level", o.level, "Level of the item")->required();
}

void addItemOptions(CLI::App& command, EditOptions& o) {
    addLevelOptions(command, o);
    command
        .add_option("--item", o.item,
                    "Bundle-local item id (the item_id column of `prosodb query`)")
        ->required();
}

void addTargetOptions(CLI::App& command, EditOptions& o) {
    auto* sample = command.add_option("--to-sample", o.toSample,
                                      "New position, in samples of the bundle's audio");
    auto* seconds = command.add_option("--to", o.toSeconds,
                                       "New position, in seconds (rounded to the nearest sample)");
    sample->excludes(seconds);
}

// A before/after state for the log's table: a schema edit's holds the whole definitions, so long
// states are cut (at a UTF-8 character's start) and end in "..."; --format json has them whole.
std::string editLogCell(const std::string& state) {
    constexpr std::size_t kMaxCell = 72;
    if (state.size() <= kMaxCell) return state;
    std::size_t cut = kMaxCell - 3;
    while (cut > 0 && (static_cast<unsigned char>(state[cut]) & 0xC0) == 0x80) --cut;
    return state.substr(0, cut) + "...";
}

// The target sample: for a boundary, the first sample after it, whose segment starts half a
// sample earlier in emuR's time convention.
std::int64_t targetSample(const EditOptions& o, double rateHz, bool boundary) {
    if (o.toSample) return *o.toSample;
    if (!o.toSeconds)
        throw Error(ErrorKind::kInvalidArgument, "edit",
                    "say where to with --to SECONDS or --to-sample N");
    return schema::secondsToSample(*o.toSeconds + (boundary ? 0.5 / rateHz : 0.0), rateHz);
}

// "0.512-0.633" -> {0.512, 0.633}; "TIME=VALUE" likewise with '='. The separator is searched
// after the first character so that a negative first number still parses.
std::pair<double, double> numberPair(const std::string& text, char separator, const char* what) {
    const std::size_t at = text.find(separator, 1);
    auto number = [&](const std::string& part) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(part, &used);
        } catch (const std::exception&) {
            used = std::string::npos;
        }
        if (used != part.size() || part.empty())
            throw Error(ErrorKind::kInvalidArgument, "edit track",
                        fmt::format("'{}' is not {}", text, what));
        return v;
    };
    if (at == std::string::npos)
        throw Error(ErrorKind::kInvalidArgument, "edit track",
                    fmt::format("'{}' is not {}", text, what));
    return {number(text.substr(0, at)), number(text.substr(at + 1))};
}

// "0000/msajc003" -> session "0000", bundle "msajc003"; "msajc003" -> any session.
schema::Bundle namedBundle(db::Corpus& corpus, const std::string& text) {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos) return pipeline::findBundle(corpus, "", text);
    return pipeline::findBundle(corpus, text.substr(0, slash), text.substr(slash + 1));
}

void addTrackEditCommand(CLI::App& edit, const std::shared_ptr<EditOptions>& o) {
    CLI::App* track = edit.add_subcommand(
        "track",
        "Correct a track by hand (stored as a new version beside the original, which is kept): "
        "delete frames (--delete FROM-TO) or move a value (--set TIME=VALUE)");
    track->add_option("BUNDLE", o->trackBundle, "The bundle, as session/bundle or bundle")
        ->required();
    track->add_option("TRACK", o->track, "The track: f0, fm, bw, ...")->required();
    auto* del = track->add_option("--delete", o->deleteRange,
                                  "Set the frames in FROM-TO seconds missing (0 Hz for f0)");
    auto* set = track->add_option("--set", o->setPoint,
                                  "Set the frame nearest TIME seconds to VALUE (in the track's "
                                  "unit)");
    del->excludes(set);
    auto* columnOption = track->add_option(
        "--column", o->column, "Only this column (0-based; --delete: default all, --set: 0)");
    auto* formantOption = track->add_option(
        "--formant", o->formant, "Only formant N (1-based: --formant 3 is column 2 of fm)");
    columnOption->excludes(formantOption);
    track->callback([o] {
        if (o->deleteRange.empty() == o->setPoint.empty())
            throw CLI::ValidationError("edit track", "give one of --delete FROM-TO and --set T=V");
        if (o->formant && *o->formant < 1)
            throw CLI::ValidationError("--formant", "counts from 1 (F1)");
        const std::optional<int> column = o->formant ? std::optional(*o->formant - 1) : o->column;
        db::Corpus corpus = db::Corpus::open(o->corpus);
        const schema::Bundle b = namedBundle(corpus, o->trackBundle);
        db::TrackEditor editor(corpus, o->user.empty() ? defaultUser() : o->user);
        db::TrackEdit e;
        if (!o->deleteRange.empty()) {
            const auto [from, to] =
                numberPair(o->deleteRange, '-', "a range FROM-TO in seconds (0.512-0.633)");
            e = editor.deleteFrames(b.id, o->track, from, to, column);
        } else {
            const auto [time, value] = numberPair(o->setPoint, '=', "TIME=VALUE (0.512=180)");
            e = editor.setValue(b.id, o->track, time, value, column.value_or(0));
        }
        const auto record = corpus.editLog().entries(b.id, 1);
        std::cerr << "edit " << e.edit << ": "
                  << (record.empty() ? std::string() : db::describeEdit(record.back()))
                  << " (track version " << e.version << ")\n";
    });
}

void printRecord(const schema::EditRecord& r, const char* verb) {
    std::cerr << verb << " edit " << r.id << " (" << r.operation << " by " << r.user << " at "
              << r.time << "): " << db::describeEdit(r) << "\n";
}

void addEditCommand(CLI::App& app) {
    auto o = std::make_shared<EditOptions>();
    CLI::App* edit = app.add_subcommand("edit",
                                        "Edit annotations with validation, each edit logged for "
                                        "undo and redo (which survive a restart)");
    edit->add_option("CORPUS", o->corpus, "Corpus file")->required();
    edit->add_option("--user", o->user, "Who edits, for the log (default: $USER)");
    edit->require_subcommand(1);

    auto open = [o] { return db::Corpus::open(o->corpus); };
    auto editor = [o](db::Corpus& corpus) {
        return db::AnnotationEditor(corpus, o->user.empty() ? defaultUser() : o->user);
    };

    CLI::App* move = edit->add_subcommand(
        "move-boundary", "Move a segment's start or end boundary (a contiguous neighbour follows)");
    addItemOptions(*move, *o);
    move->add_option("--side", o->side, "Which boundary of the item: start or end")
        ->check(CLI::IsMember({"start", "end"}));
    addTargetOptions(*move, *o);
    move->callback([o, open, editor] {
        db::Corpus corpus = open();
        const schema::Bundle b = pipeline::findBundle(corpus, o->session, o->bundle);
        const auto side = o->side == "start" ? db::BoundarySide::kStart : db::BoundarySide::kEnd;
        const auto id = editor(corpus).moveBoundary(b.id, o->level, o->item, side,
                                                    targetSample(*o, b.sampleRate, true));
        std::cerr << "edit " << id << ": moved the " << o->side << " of " << o->level << " item "
                  << o->item << "\n";
    });

    CLI::App* event = edit->add_subcommand("move-event", "Move an event");
    addItemOptions(*event, *o);
    addTargetOptions(*event, *o);
    event->callback([o, open, editor] {
        db::Corpus corpus = open();
        const schema::Bundle b = pipeline::findBundle(corpus, o->session, o->bundle);
        const auto id = editor(corpus).moveEvent(b.id, o->level, o->item,
                                                 targetSample(*o, b.sampleRate, false));
        std::cerr << "edit " << id << ": moved " << o->level << " event " << o->item << "\n";
    });

    CLI::App* label =
        edit->add_subcommand("set-label", "Set an item's label (legal labels are enforced)");
    addItemOptions(*label, *o);
    label->add_option("--attribute", o->attribute, "Attribute to set (default: the level's own)");
    label->add_option("LABEL", o->label, "The new label")->required();
    label->callback([o, open, editor] {
        db::Corpus corpus = open();
        const schema::Bundle b = pipeline::findBundle(corpus, o->session, o->bundle);
        const auto id = editor(corpus).setLabel(b.id, o->level, o->item, o->attribute, o->label);
        std::cerr << "edit " << id << ": set the label of " << o->level << " item " << o->item
                  << "\n";
    });

    CLI::App* split = edit->add_subcommand(
        "split", "Split a segment in two at a new boundary (the new item follows it)");
    addItemOptions(*split, *o);
    addTargetOptions(*split, *o);
    split->add_option("LABEL", o->label, "The new item's label (legal labels are enforced)")
        ->required();
    split->callback([o, open, editor] {
        db::Corpus corpus = open();
        const schema::Bundle b = pipeline::findBundle(corpus, o->session, o->bundle);
        const auto r = editor(corpus).splitSegment(b.id, o->level, o->item,
                                                   targetSample(*o, b.sampleRate, true), o->label);
        std::cerr << "edit " << r.edit << ": split " << o->level << " item " << o->item
                  << ", new item " << r.localId << "\n";
    });

    CLI::App* merge = edit->add_subcommand(
        "merge", "Delete the boundary after a segment, merging it with the next one");
    addItemOptions(*merge, *o);
    merge->add_option("--label", o->mergedLabel,
                      "The merged item's label (default: the two labels joined)");
    merge->callback([o, open, editor] {
        db::Corpus corpus = open();
        const schema::Bundle b = pipeline::findBundle(corpus, o->session, o->bundle);
        const auto id = editor(corpus).mergeSegments(b.id, o->level, o->item, o->mergedLabel);
        std::cerr << "edit " << id << ": merged " << o->level << " item " << o->item
                  << " with the next one\n";
    });

    CLI::App* add = edit->add_subcommand(
        "add-event", "Add an event (linked to the item above that holds its time)");
    addLevelOptions(*add, *o);
    addTargetOptions(*add, *o);
    add->add_option("LABEL", o->label, "The event's label (legal labels are enforced)")->required();
    add->callback([o, open, editor] {
        db::Corpus corpus = open();
        const schema::Bundle b = pipeline::findBundle(corpus, o->session, o->bundle);
        const auto r = editor(corpus).addEvent(b.id, o->level,
                                               targetSample(*o, b.sampleRate, false), o->label);
        std::cerr << "edit " << r.edit << ": added " << o->level << " event " << r.localId << "\n";
    });

    CLI::App* remove = edit->add_subcommand("delete-event", "Delete an event and its links");
    addItemOptions(*remove, *o);
    remove->callback([o, open, editor] {
        db::Corpus corpus = open();
        const schema::Bundle b = pipeline::findBundle(corpus, o->session, o->bundle);
        const auto id = editor(corpus).deleteEvent(b.id, o->level, o->item);
        std::cerr << "edit " << id << ": deleted " << o->level << " event " << o->item << "\n";
    });

    addTrackEditCommand(*edit, o);

    edit->add_subcommand("undo", "Revert the newest edit not yet undone")->callback([open, editor] {
        db::Corpus corpus = open();
        const auto r = editor(corpus).undo();
        if (!r) throw Error(ErrorKind::kNotFound, "edit undo", "there is no edit to undo");
        printRecord(*r, "undid");
    });
    edit->add_subcommand("redo", "Re-apply the oldest undone edit")->callback([open, editor] {
        db::Corpus corpus = open();
        const auto r = editor(corpus).redo();
        if (!r) throw Error(ErrorKind::kNotFound, "edit redo", "there is no undone edit to redo");
        printRecord(*r, "redid");
    });

    CLI::App* log = edit->add_subcommand("log", "The edit history: who changed what, when");
    log->add_option("--bundle", o->bundle, "Only this bundle's edits");
    log->add_option("--session", o->session, "Session of the bundle");
    log->add_option("--limit", o->limit, "At most this many of the newest edits")
        ->capture_default_str();
    addFormatOption(*log, o->format);
    log->callback([o] {
        db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
        std::optional<schema::RowId> bundleId;
        if (!o->bundle.empty()) bundleId = pipeline::findBundle(corpus, o->session, o->bundle).id;
        json rows = json::array();
        Table table(
            {"id", "time", "user", "bundle", "operation", "state", "change", "before", "after"});
        for (const auto& r : corpus.editLog().entries(bundleId, o->limit)) {
            std::string bundle;
            if (r.bundleId) {
                const schema::Bundle b = corpus.sessions().bundle(*r.bundleId);
                bundle = b.sessionName + "/" + b.name;
            }
            const char* state = r.undone ? "undone" : "done";
            rows.push_back({{"id", r.id},
                            {"time", r.time},
                            {"user", r.user},
                            {"bundle", bundle},
                            {"operation", r.operation},
                            {"state", state},
                            {"change", db::describeEdit(r)},
                            {"before", json::parse(r.before)},
                            {"after", json::parse(r.after)}});
            table.add({std::to_string(r.id), r.time, r.user, bundle, r.operation, state,
                       db::describeEdit(r), editLogCell(r.before), editLogCell(r.after)});
        }
        if (o->format == Format::kJson) {
            printJson(std::cout, rows);
        } else {
            table.print(std::cout);
        }
    });
}

const CommandRegistration kEdit{"", 36, addEditCommand};

}  // namespace

}  // namespace prosodb::cli
