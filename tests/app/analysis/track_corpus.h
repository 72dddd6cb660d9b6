// tests/app/analysis/track_corpus.h: small corpora with a Phone (SEGMENT) and a Tone (EVENT) level
// and synthetic tracks of known values.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "schema/hierarchy.h"
#include "schema/track.h"

namespace prosodb::testing {

// Two unlinked time-bearing levels, enough for queries like "Phone == a" and "Tone == H".
inline schema::HierarchyDef phoneToneHierarchy() {
    schema::HierarchyDef def;
    def.levels.push_back({"Phone", schema::LevelType::kSegment, {{"Phone", {}, {}}}});
    def.levels.push_back({"Tone", schema::LevelType::kEvent, {{"Tone", {}, {}}}});
    return def;
}

struct SegmentSpec {
    std::string label;
    std::int64_t sampleStart = 0;
    std::int64_t sampleDur = 0;
};

struct EventSpec {
    std::string label;
    std::int64_t samplePoint = 0;
};

// Adds a 20 kHz bundle (media path only; nothing reads the audio) with the segments on Phone
// and the events on Tone, returning its id.
inline schema::RowId addPhoneBundle(db::Corpus& corpus,
                                    schema::RowId sessionId,
                                    const std::string& name,
                                    std::int64_t samples,
                                    const std::vector<SegmentSpec>& segments,
                                    const std::vector<EventSpec>& events = {}) {
    schema::Bundle b;
    b.sessionId = sessionId;
    b.name = name;
    b.sampleRate = 20000;
    b.samples = samples;
    b.media.path = name + ".wav";
    b.media.format = "WAV";
    b.media.size = 2 * samples + 44;
    b.media.sha256 = std::string(64, 'a');
    const schema::RowId id = corpus.sessions().addBundle(b);
    schema::Annotation annotation;
    std::int64_t localId = 1;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        schema::Item item;
        item.localId = localId++;
        item.level = "Phone";
        item.seqIdx = static_cast<std::int64_t>(i);
        item.sampleStart = segments[i].sampleStart;
        item.sampleDur = segments[i].sampleDur;
        item.labels.push_back({"Phone", segments[i].label});
        annotation.items.push_back(item);
    }
    for (std::size_t i = 0; i < events.size(); ++i) {
        schema::Item item;
        item.localId = localId++;
        item.level = "Tone";
        item.seqIdx = static_cast<std::int64_t>(i);
        item.samplePoint = events[i].samplePoint;
        item.labels.push_back({"Tone", events[i].label});
        annotation.items.push_back(item);
    }
    corpus.hierarchy().writeAnnotation(id, annotation);
    return id;
}

// Stores a track whose frame k is at startTime + k / frameRate with `columns` values per frame.
inline void putTrack(db::Corpus& corpus,
                     schema::RowId bundleId,
                     const std::string& name,
                     double startTime,
                     double frameRate,
                     std::vector<double> values,
                     int columns = 1,
                     const std::string& unit = "") {
    schema::Track t;
    t.bundleId = bundleId;
    t.name = name;
    t.startTime = startTime;
    t.frameRate = frameRate;
    t.columns = columns;
    t.unit = unit;
    t.algorithm = "test";
    t.values = std::move(values);
    corpus.tracks().put(t);
}

// A new corpus at `path` with phoneToneHierarchy() and one session "s1", whose id goes to
// `sessionId`.
inline db::Corpus createPhoneToneCorpus(const std::filesystem::path& path,
                                        schema::RowId& sessionId) {
    db::CreateOptions create;
    create.hierarchy = phoneToneHierarchy();
    db::Corpus corpus = db::Corpus::create(path, create);
    schema::Session session;
    session.name = "s1";
    sessionId = corpus.sessions().addSession(session);
    return corpus;
}

// The group comparison corpus: eight bundles "b0" … "b7", each with one Phone segment [99.975,
// 299.975] ms (200 ms) labelled a (b0–b3) or b (b4–b7) and an f0 track (100 Hz frames, unit Hz)
// constant over the bundle: a at 100, 102, 104, 106 Hz, b at 110, 112, 114, 116 Hz.
inline void buildF0GroupCorpus(const std::filesystem::path& path) {
    schema::RowId sessionId = 0;
    db::Corpus corpus = createPhoneToneCorpus(path, sessionId);
    for (int i = 0; i < 8; ++i) {
        const bool a = i < 4;
        const schema::RowId b = addPhoneBundle(corpus, sessionId, "b" + std::to_string(i), 10000,
                                               {{a ? "a" : "b", 2000, 3999}});
        putTrack(corpus, b, "f0", 0.0, 100,
                 std::vector<double>(50, (a ? 100.0 : 110.0) + 2.0 * (i % 4)), 1, "Hz");
    }
}

}  // namespace prosodb::testing
