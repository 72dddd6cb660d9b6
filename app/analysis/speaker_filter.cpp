// app/analysis/speaker_filter.cpp: matching speakers' metadata, and the bundles of those speakers.
#include "app/analysis/speaker_filter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {

using schema::Error;
using schema::ErrorKind;

// The whole text as a finite number, or nothing ("40", "1.5e3"; not "40 years", not "nan").
std::optional<double> speakerFilterNumber(std::string_view text) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
    return v;
}

bool speakerFilterMatches(const nlohmann::json& stored, const std::string& wanted) {
    if (stored.is_number()) {
        const auto w = speakerFilterNumber(wanted);
        return w && stored.get<double>() == *w;
    }
    if (stored.is_string()) return stored.get<std::string>() == wanted;
    if (stored.is_boolean()) return (stored.get<bool>() ? "true" : "false") == wanted;
    return stored.dump() == wanted;  // null, arrays, objects: their JSON text
}

// A speaker's metadata as an object; text that is not a JSON object reads as no metadata.
nlohmann::json speakerFilterMetadata(const schema::Speaker& speaker) {
    nlohmann::json metadata = nlohmann::json::parse(speaker.metadata, nullptr, false);
    if (!metadata.is_object()) return nlohmann::json::object();
    metadata["name"] = speaker.name;  // the special key: it wins over a metadata field "name"
    return metadata;
}

}  // namespace

SpeakerCondition parseSpeakerCondition(std::string_view text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw Error(ErrorKind::kInvalidArgument, "--speaker-where",
                    fmt::format("'{}' is not KEY=VALUE (e.g. sex=f, age=40, name=a)", text));
    return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

std::set<schema::RowId> bundlesOfSpeakersWhere(db::Corpus& corpus,
                                               std::span<const SpeakerCondition> conditions) {
    std::map<schema::RowId, nlohmann::json> metadata;
    std::set<std::string> keys{"name"};
    for (const schema::Speaker& s : corpus.sessions().speakers()) {
        nlohmann::json m = speakerFilterMetadata(s);
        for (const auto& [key, value] : m.items()) keys.insert(key);
        metadata.emplace(s.id, std::move(m));
    }
    for (const SpeakerCondition& c : conditions) {
        if (keys.count(c.key)) continue;
        std::string known;
        for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
        throw Error(ErrorKind::kNotFound, "--speaker-where " + c.key + "=" + c.value,
                    fmt::format("no speaker has metadata '{}'; the keys are: {}", c.key, known));
    }
    std::set<schema::RowId> sessions;
    for (const schema::Session& session : corpus.sessions().sessions()) {
        if (!session.speakerId) continue;
        const auto it = metadata.find(*session.speakerId);
        if (it == metadata.end()) continue;
        const nlohmann::json& m = it->second;
        const bool all = std::all_of(conditions.begin(), conditions.end(), [&](const auto& c) {
            const auto field = m.find(c.key);
            return field != m.end() && speakerFilterMatches(*field, c.value);
        });
        if (all) sessions.insert(session.id);
    }
    std::set<schema::RowId> bundles;
    for (const schema::Bundle& b : corpus.sessions().bundles())
        if (sessions.count(b.sessionId)) bundles.insert(b.id);
    return bundles;
}

void keepSpeakersWhere(db::Corpus& corpus,
                       std::span<const SpeakerCondition> conditions,
                       db::eql::ResultList& rows) {
    if (conditions.empty()) return;
    const std::set<schema::RowId> keep = bundlesOfSpeakersWhere(corpus, conditions);
    std::erase_if(rows, [&](const db::eql::ResultRow& r) { return !keep.count(r.bundleId); });
}

}  // namespace prosodb::analysis
