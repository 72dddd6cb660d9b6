// tests/app/analysis/viseme_corpus.h: a small corpus of words synthesised with the coarticulation
// model and the default rig, with perfect fits, for the viseme library tests.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "app/analysis/synthetic_mark.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/synth_mocap.h"
#include "db/corpus.h"
#include "db/fit_store.h"
#include "db/hierarchy_store.h"
#include "db/rig_store.h"
#include "db/session_store.h"
#include "db/take_store.h"
#include "fitting/coarticulation.h"
#include "fitting/face_rig.h"
#include "importers/file_hash.h"
#include "importers/rig_file.h"
#include "schema/hierarchy.h"

namespace prosodb::testing {

// The synthesis table: every dominance alpha 1, theta 60/s, so that a vowel of 160 ms between
// 80 ms consonants reaches its target at its midpoint to within 0.2% of the neighbours'
// difference. AH opens the jaw 0.4 (unit: the parameter's, 1 = 40°); stress scales a vowel's
// deviation from rest by 0.8 (AH0) or 1.2 (AH1): the known factor AH1/AH0 is 1.5. The session
// conditions scale everything by 0.9 (soft), 1 (normal), 1.1 (loud).
inline fitting::VisemeTable visemeTestTable() {
    fitting::VisemeTable t;
    fitting::Dominance d;
    d.alpha = 1.0;
    d.thetaBefore = 60.0;
    d.thetaAfter = 60.0;
    t.rest.dominance.fill(d);
    t.silenceLabels = {"", "pau"};
    t.stressScale = {0.8, 1.2, 1.0};
    t.unmarkedStress = 1.0;
    t.conditionScale = {{"normal", 1.0}, {"soft", 0.9}, {"loud", 1.1}};
    const auto add = [&](const std::string& p, std::map<int, double> targets) {
        fitting::Viseme v;
        v.dominance.fill(d);
        for (const auto& [k, value] : targets) v.target[static_cast<std::size_t>(k)] = value;
        t.phonemes[p] = v;
    };
    // k0 OPEN_JAW, k3 ORB_ORIS, k4/k5 RIS, k12 DEP_INF, k14 MENTALIS, k17/k18 INCISIVE.
    add("AH", {{0, 0.4}, {12, 0.1}});
    add("AW", {{0, 0.5}, {3, 0.3}});
    add("IH", {{0, 0.2}, {4, 0.3}, {5, 0.3}});
    add("ER", {{0, 0.2}, {3, 0.2}});
    add("OW", {{0, 0.3}, {3, 0.6}});
    add("B", {{0, 0.02}, {14, 0.4}});
    add("M", {{0, 0.02}, {14, 0.35}});
    add("V", {{0, 0.05}, {18, 0.5}});
    add("F", {{0, 0.05}, {18, 0.5}});
    add("T", {{0, 0.1}});
    add("K", {{0, 0.15}});
    add("S", {{0, 0.06}, {4, 0.2}, {5, 0.2}});
    add("N", {{0, 0.1}});
    add("JH", {{0, 0.1}, {3, 0.4}});
    return t;
}

// The words and their phonemes (CMU with stress), each recorded once per session.
inline const std::vector<std::pair<std::string, std::vector<std::string>>>& visemeTestWords() {
    static const std::vector<std::pair<std::string, std::vector<std::string>>> kWords{
        {"about", {"AH0", "B", "AW1", "T"}},
        {"above", {"AH0", "B", "AH1", "V"}},
        {"become", {"B", "IH0", "K", "AH1", "M"}},
        {"butter", {"B", "AH1", "T", "ER0"}},
        {"judgment", {"JH", "AH1", "JH", "M", "AH0", "N", "T"}},
        {"sofa", {"S", "OW1", "F", "AH0"}},
    };
    return kWords;
}

// Word (ITEM: Word, Text) > Phoneme (SEGMENT).
inline schema::HierarchyDef wordPhonemeHierarchy() {
    schema::HierarchyDef def;
    def.levels.push_back({"Word", schema::LevelType::kItem, {{"Word", {}, {}}, {"Text", {}, {}}}});
    def.levels.push_back({"Phoneme", schema::LevelType::kSegment, {{"Phoneme", {}, {}}}});
    def.links.push_back({"Word", "Phoneme", schema::LinkType::kOneToMany});
    return def;
}

struct VisemeCorpusOptions {
    std::vector<std::string> conditions{"soft", "normal",
                                        "loud"};  // One session each per repetition.
    int repetitions = 1;    // Sessions "s_<condition>", then "s_<condition>_2" ...
    double noiseMm = 0.05;  // Marker noise of the synthesised takes, per axis.
    bool fitted = true;     // Store a (perfect) fit of every take.
    // Mark the takes synthetic, as importing prosodb synth-mocap's C3D does; unmarked, they stand
    // for a capture.
    bool marked = false;
};

// Builds the corpus: per session and word one 16 kHz bundle "pau word pau" (pau 0.3 s,
// vowels 0.16 s, consonants 0.08 s); its parameters from pipeline::synthesiseParameters over
// visemeTestTable() at 120 fps with the session's condition scale; its take the rig's virtual
// markers for those parameters with Gaussian noise (pipeline::synthesiseMocap without head
// motion or dropouts: already head-aligned); and, instead of running the solver (seconds per
// take), a fit whose parameters are the synthesis truth, stored with the default rig, as
// fitStoredTake would store it. The fit is "perfect" by construction, so tests of the library
// measure the library, not the solver.
inline void buildVisemeCorpus(const std::filesystem::path& path,
                              const VisemeCorpusOptions& options = {}) {
    db::CreateOptions create;
    create.hierarchy = wordPhonemeHierarchy();
    db::Corpus corpus = db::Corpus::create(path, create);
    const fitting::RigDefinition definition = pipeline::loadRig("default");
    const fitting::FaceRig rig(definition);
    const fitting::Coarticulation model(visemeTestTable());
    schema::Rig rigRow;
    rigRow.name = definition.name;
    rigRow.json = importers::rigToJson(definition);
    rigRow.sha256 = importers::sha256(
        {reinterpret_cast<const std::uint8_t*>(rigRow.json.data()), rigRow.json.size()});
    const schema::RowId rigId = corpus.rigs().add(rigRow);
    constexpr double kRate = 16000.0;
    unsigned seed = 1;
    for (int repetition = 1; repetition <= options.repetitions; ++repetition)
        for (const std::string& condition : options.conditions) {
            schema::Session session;
            session.name =
                "s_" + condition + (repetition > 1 ? "_" + std::to_string(repetition) : "");
            session.repetition = repetition;
            session.condition = condition;
            const schema::RowId sessionId = corpus.sessions().addSession(session);
            for (const auto& [word, phonemes] : visemeTestWords()) {
                std::vector<std::pair<std::string, double>> spans{{"pau", 0.3}};
                for (const std::string& p : phonemes) {
                    const bool vowel = p.back() >= '0' && p.back() <= '9';
                    spans.push_back({p, vowel ? 0.16 : 0.08});
                }
                spans.push_back({"pau", 0.3});
                std::vector<fitting::PhoneSegment> segments;
                schema::Annotation annotation;
                schema::Item w;
                w.localId = 1;
                w.level = "Word";
                w.labels = {{"Word", word}, {"Text", word}};
                annotation.items.push_back(w);
                std::int64_t sample = 0;
                for (std::size_t i = 0; i < spans.size(); ++i) {
                    const auto samples = static_cast<std::int64_t>(spans[i].second * kRate);
                    schema::Item item;
                    item.localId = static_cast<std::int64_t>(i) + 2;
                    item.level = "Phoneme";
                    item.seqIdx = static_cast<std::int64_t>(i);
                    item.sampleStart = sample;
                    item.sampleDur = samples - 1;
                    item.labels = {{"Phoneme", spans[i].first}};
                    annotation.items.push_back(item);
                    if (spans[i].first != "pau") annotation.links.push_back({1, item.localId, ""});
                    segments.push_back(fitting::phoneSegment(spans[i].first, sample / kRate,
                                                             (sample + samples) / kRate));
                    sample += samples;
                }
                schema::Bundle b;
                b.sessionId = sessionId;
                b.name = word;
                b.sampleRate = kRate;
                b.samples = sample;
                b.media.path = word + ".wav";
                b.media.format = "WAV";
                b.media.size = 2 * sample + 44;
                b.media.sha256 = std::string(64, 'a');
                const schema::RowId bundleId = corpus.sessions().addBundle(b);
                corpus.hierarchy().writeAnnotation(bundleId, annotation);

                pipeline::SynthMocapOptions synth;
                synth.condition = condition;
                synth.noiseMm = options.noiseMm;
                synth.dropoutRate = 0;
                synth.headRotationDeg = 0;
                synth.headTranslationMm = 0;
                synth.referenceObject = false;
                synth.seed = seed++;
                pipeline::SynthMocap s = pipeline::synthesiseMocap(rig, model, segments, synth);
                s.take.bundleId = bundleId;
                s.take.name = "synth";
                if (options.marked)
                    s.take.settings = analysis::withSyntheticNote("{}", s.description);
                const schema::RowId takeId = corpus.takes().add(s.take);
                if (!options.fitted) continue;
                schema::Fit fit;
                fit.takeId = takeId;
                fit.rigId = rigId;
                fit.method = "lm";
                fit.settings = R"({"method":"lm","note":"synthesis truth"})";
                fit.frames = s.take.frames;
                fit.parameters = fitting::kRigParameters;
                fit.stages = 1;
                for (std::int64_t f = 0; f < fit.frames; ++f) {
                    const auto& k = s.truth.values[static_cast<std::size_t>(std::min<std::int64_t>(
                        f, static_cast<std::int64_t>(s.truth.values.size()) - 1))];
                    fit.values.insert(fit.values.end(), k.begin(), k.end());
                    fit.errors.push_back(0.0);
                    fit.outcomes.push_back(0);
                }
                corpus.fits().add(fit);
            }
        }
}

}  // namespace prosodb::testing
