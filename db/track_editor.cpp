// db/track_editor.cpp: track corrections as whole new versions; the log holds the version numbers.
#include "db/track_editor.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "db/transaction.h"
#include "schema/error.h"
#include "schema/track.h"

namespace prosodb::db {

using nlohmann::json;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

constexpr const char* kTrackEditPrefix = "track-";
// Frame times computed from seconds are compared with this slack, so that a range given by the
// times `prosodb tracks` prints (rounded to the microsecond) includes its end frames.
constexpr double kTrackEditSlackFrames = 1e-3;

std::string trackEditBundle(Corpus& corpus, RowId bundleId) {
    const schema::Bundle b = corpus.sessions().bundle(bundleId);
    return fmt::format("{}/{}", b.sessionName, b.name);
}

schema::Track currentTrack(Corpus& corpus,
                           RowId bundleId,
                           const std::string& name,
                           const std::string& where) {
    auto track = corpus.tracks().find(bundleId, name);
    if (!track) throw Error(ErrorKind::kNotFound, where, "the bundle has no such track");
    if (track->frames() == 0) throw Error(ErrorKind::kInvalidArgument, where, "it has no frames");
    return *track;
}

void checkTrackColumn(const schema::Track& t, int column, const std::string& where) {
    if (column < 0 || column >= t.columns) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("has {} column(s) (0 to {}), not column {}", t.columns,
                                t.columns - 1, column));
    }
}

double frameTime(const schema::Track& t, std::int64_t frame) {
    return t.startTime + static_cast<double>(frame) / t.frameRate;
}

std::string frameSpan(const schema::Track& t) {
    return fmt::format("its {} frames lie at {:.3f}–{:.3f} s", t.frames(), frameTime(t, 0),
                       frameTime(t, t.frames() - 1));
}

json trackState(const schema::Track& t) {
    return {{"track", t.name}, {"track_id", t.id}, {"version", t.version}};
}

}  // namespace

TrackEditor::TrackEditor(Corpus& corpus, std::string user)
    : m_corpus(corpus), m_user(std::move(user)) {
    if (m_user.empty())
        throw Error(ErrorKind::kInvalidArgument, "edit", "an edit needs a user name");
}

namespace {

// Stores `values` as the track's next version with its log entry, in the caller's transaction.
TrackEdit commitTrackVersion(Corpus& corpus,
                             const std::string& user,
                             const schema::Track& before,
                             const std::vector<double>& values,
                             json after,
                             const std::string& operation) {
    corpus.editLog().discardUndone();
    const auto kept = corpus.tracks().versions(before.bundleId, before.name);
    const std::int64_t version = kept.empty() ? 1 : kept.back().version + 1;
    after["track"] = before.name;
    after["track_id"] = before.id;
    after["version"] = version;
    schema::EditRecord r;
    r.user = user;
    r.bundleId = before.bundleId;
    r.operation = operation;
    r.before = trackState(before).dump();
    r.after = after.dump();
    const RowId edit = corpus.editLog().append(r);
    const std::int64_t stored = corpus.tracks().addVersion(before.id, values, edit);
    if (stored != version) {
        throw Error(ErrorKind::kConflict, fmt::format("track {}", before.name),
                    fmt::format("version {} was stored as {}", version, stored));
    }
    return {edit, version, after.value("first_frame", std::int64_t{0}),
            after.value("last_frame", std::int64_t{0})};
}

}  // namespace

TrackEdit TrackEditor::deleteFrames(
    RowId bundleId, const std::string& name, double fromS, double toS, std::optional<int> column) {
    const std::string bundle = trackEditBundle(m_corpus, bundleId);
    const std::string where = fmt::format("{}: track {}", bundle, name);
    if (!std::isfinite(fromS) || !std::isfinite(toS) || fromS > toS) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{}–{} s is not a time range (from <= to)", fromS, toS));
    }
    Transaction t = m_corpus.transaction();
    const schema::Track track = currentTrack(m_corpus, bundleId, name, where);
    if (column) checkTrackColumn(track, *column, where);
    const double rate = track.frameRate;
    const auto first = std::max<std::int64_t>(
        0, static_cast<std::int64_t>(
               std::ceil((fromS - track.startTime) * rate - kTrackEditSlackFrames)));
    const auto last = std::min<std::int64_t>(
        track.frames() - 1, static_cast<std::int64_t>(std::floor((toS - track.startTime) * rate +
                                                                 kTrackEditSlackFrames)));
    if (first > last) {
        throw Error(
            ErrorKind::kInvalidArgument, where,
            fmt::format("no frame lies in {:.3f}–{:.3f} s ({})", fromS, toS, frameSpan(track)));
    }
    std::vector<double> values = track.values;
    const double missing = schema::missingTrackValue(track);
    for (std::int64_t f = first; f <= last; ++f) {
        for (int c = 0; c < track.columns; ++c) {
            if (!column || c == *column)
                values[static_cast<std::size_t>(f * track.columns + c)] = missing;
        }
    }
    json after = {{"bundle", bundle},
                  {"first_frame", first},
                  {"last_frame", last},
                  {"from_s", frameTime(track, first)},
                  {"to_s", frameTime(track, last)},
                  {"column", column ? json(*column) : json(nullptr)}};
    const TrackEdit out =
        commitTrackVersion(m_corpus, m_user, track, values, after, "track-delete-frames");
    t.commit();
    return out;
}

TrackEdit TrackEditor::setValue(
    RowId bundleId, const std::string& name, double timeS, double value, int column) {
    const std::string bundle = trackEditBundle(m_corpus, bundleId);
    const std::string where = fmt::format("{}: track {}", bundle, name);
    Transaction t = m_corpus.transaction();
    const schema::Track track = currentTrack(m_corpus, bundleId, name, where);
    checkTrackColumn(track, column, where);
    if (!std::isfinite(timeS)) {
        throw Error(ErrorKind::kInvalidArgument, where, fmt::format("time {} s", timeS));
    }
    const double at = (timeS - track.startTime) * track.frameRate;
    const auto frame = static_cast<std::int64_t>(std::llround(at));
    if (frame < 0 || frame >= track.frames()) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{:.3f} s is outside the track ({})", timeS, frameSpan(track)));
    }
    if (!std::isfinite(value) || (schema::isPitchTrack(track) && value <= 0)) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} {} is no value for it{}", value, track.unit,
                                schema::isPitchTrack(track)
                                    ? " (0 Hz is unvoiced: delete the frame instead)"
                                    : ""));
    }
    std::vector<double> values = track.values;
    const auto index = static_cast<std::size_t>(frame * track.columns + column);
    const double old = values[index];
    values[index] = value;
    json after = {{"bundle", bundle},
                  {"first_frame", frame},
                  {"last_frame", frame},
                  {"from_s", frameTime(track, frame)},
                  {"to_s", frameTime(track, frame)},
                  {"column", track.columns > 1 ? json(column) : json(nullptr)},
                  {"old_value", std::isfinite(old) ? json(old) : json(nullptr)},
                  {"value", value}};
    const TrackEdit out =
        commitTrackVersion(m_corpus, m_user, track, values, after, "track-set-value");
    t.commit();
    return out;
}

bool isTrackEdit(const schema::EditRecord& record) {
    return record.operation.rfind(kTrackEditPrefix, 0) == 0;
}

void checkTrackReplay(Corpus& corpus,
                      const schema::EditRecord& record,
                      bool undo,
                      const std::string& where) {
    const json before = json::parse(record.before, nullptr, false);
    const json after = json::parse(record.after, nullptr, false);
    if (!before.is_object() || !after.is_object() || !record.bundleId)
        throw Error(ErrorKind::kCorrupt, where, "the entry holds no track versions");
    const std::string name = after.value("track", std::string());
    const auto track = corpus.tracks().find(*record.bundleId, name);
    if (!track || track->id != after.value("track_id", RowId{0})) {
        throw Error(ErrorKind::kConflict, where,
                    fmt::format("track {} has been replaced or removed since", name));
    }
    const std::int64_t expected = (undo ? after : before).value("version", std::int64_t{-1});
    if (track->version != expected) {
        throw Error(
            ErrorKind::kConflict, where,
            fmt::format("track {} is at version {}, not {}", name, track->version, expected));
    }
    const std::int64_t made = after.value("version", std::int64_t{-1});
    if (!undo && !corpus.tracks().find(*record.bundleId, name, made)) {
        throw Error(ErrorKind::kConflict, where,
                    fmt::format("track {} no longer has version {}", name, made));
    }
}

}  // namespace prosodb::db
