// app/pipeline/demo.cpp: the demo's stages, each calling the same pipeline steps the CLI commands
// run.
#include "app/pipeline/demo.h"

#include <algorithm>
#include <chrono>
#include <span>
#include <system_error>

#include <fmt/format.h>

#include "app/pipeline/align_take.h"
#include "app/pipeline/analyse.h"
#include "app/pipeline/demo_corpus.h"
#include "app/pipeline/fit_take.h"
#include "app/pipeline/import_festival.h"
#include "app/pipeline/import_mocap.h"
#include "app/pipeline/phone_labels.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/segment.h"
#include "app/pipeline/synth_mocap.h"
#include "app/pipeline/take_measures.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "fitting/face_rig.h"
#include "fitting/marker_measure.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

// Festival's own controls for the thesis's speaking conditions. kal_diphone speaks at about
// 105 Hz (sd 14): loud speech is higher, wider and louder, soft speech lower, narrower and
// quieter; fast and slow stretch every segment's duration.
importers::FestivalControls controlsFor(const std::string& condition) {
    importers::FestivalControls c;
    c.voice = "kal_diphone";
    if (condition == "loud") {
        c.gain = 1.35;  // kal_diphone clips (Festival clamps at ±32766) from about 1.4.
        c.f0Mean = 125.0;
        c.f0Range = 22.0;
    } else if (condition == "soft") {
        c.gain = 0.45;
        c.f0Mean = 98.0;
        c.f0Range = 9.0;
    } else if (condition == "fast") {
        c.durationStretch = 0.75;
    } else if (condition == "slow") {
        c.durationStretch = 1.4;
    }
    return c;
}

// Removes only what a demo makes, so that a DIR holding other files keeps them.
void clearPreviousDemo(const fs::path& dir) {
    std::error_code ec;
    for (const char* file :
         {"demo.prosodb", "demo.prosodb-wal", "demo.prosodb-shm", "demo.prosodb-journal"}) {
        fs::remove(dir / file, ec);
    }
    for (const char* folder : {"audio", "mocap", "report"}) fs::remove_all(dir / folder, ec);
}

class StageClock {
public:
    StageClock(DemoResult& result, std::string name) : m_result(result), m_name(std::move(name)) {}
    void done(std::string summary) {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        m_result.stages.push_back({m_name, seconds, std::move(summary)});
    }

private:
    DemoResult& m_result;
    std::string m_name;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

// The vowel space of AH0 and AH1 and the centroid of every vowel's mean (DemoResult).
void measureDemoVowels(db::Corpus& corpus, DemoResult& result) {
    db::eql::QueryEngine engine(result.corpus);
    analysis::TrackSource source(corpus);
    analysis::VowelOptions byStress;
    byStress.grouping = analysis::VowelGrouping::kPhonemeStress;
    result.stressVowels =
        analysis::measureVowels(corpus, source, engine.query("Phoneme =~ '^AH[01]$'"), byStress);
    analysis::VowelOptions byPhoneme;
    byPhoneme.grouping = analysis::VowelGrouping::kPhoneme;
    const analysis::VowelSpace all = analysis::measureVowels(
        corpus, source, engine.query("Phoneme =~ '^[A-Z]+[012]$'"), byPhoneme);
    if (all.groups.empty()) return;
    double f1 = 0, f2 = 0;
    for (const analysis::VowelGroup& g : all.groups) {
        f1 += g.meanF1;
        f2 += g.meanF2;
    }
    result.centroidVowels = all.groups.size();
    result.vowelCentroidF1 = f1 / static_cast<double>(all.groups.size());
    result.vowelCentroidF2 = f2 / static_cast<double>(all.groups.size());
}

// The sessions of a large corpus: the thesis's six over and over, numbered on.
std::vector<DemoSession> largeCorpusSessions(std::size_t bundles, std::size_t prompts) {
    std::vector<DemoSession> out;
    const std::size_t count = (bundles + prompts - 1) / prompts;
    for (std::size_t i = 0; i < count; ++i) {
        const DemoSession& base = thesisSessions()[i % thesisSessions().size()];
        const int round = static_cast<int>(i / thesisSessions().size());
        DemoSession s = base;
        s.repetition = base.repetition + round * (base.condition == "normal" ? 2 : 1);
        s.name = fmt::format("{}_{}", base.condition, s.repetition);
        out.push_back(s);
    }
    return out;
}

std::vector<DemoSession> chosenSessions(const DemoOptions& options) {
    if (options.bundles > 0) {
        if (!options.sessions.empty() || options.items > 0) {
            throw Error(ErrorKind::kInvalidArgument, "demo",
                        "a large corpus (--bundles) takes neither --items nor --sessions");
        }
        return largeCorpusSessions(options.bundles, thesisItems().size());
    }
    if (options.sessions.empty()) return thesisSessions();
    std::vector<DemoSession> out;
    for (const std::string& name : options.sessions) {
        auto it = std::find_if(thesisSessions().begin(), thesisSessions().end(),
                               [&](const DemoSession& s) { return s.name == name; });
        if (it == thesisSessions().end()) {
            throw Error(
                ErrorKind::kInvalidArgument, "demo",
                fmt::format(
                    "no session {} (the thesis's are normal_1, normal_2, loud, soft, fast, slow)",
                    name));
        }
        out.push_back(*it);
    }
    return out;
}

// Festival's timings are the truth the synthetic capture followed; the aligner replaces them in
// the corpus (as a lab's corpus gets its times) and is scored against them.
void segmentDemo(db::Corpus& corpus,
                 const std::vector<schema::Bundle>& bundles,
                 int jobs,
                 DemoResult& result) {
    SegmentOptions options;
    options.replace = true;
    options.jobs = jobs;
    std::vector<schema::Annotation> truth;
    for (const schema::Bundle& b : bundles) {
        truth.push_back(corpus.hierarchy().readAnnotation(b.id));
        std::string text;
        for (const schema::Item& item : truth.back().items)
            if (item.level == "Utterance" && !item.labels.empty()) text = item.labels.front().value;
        options.prompts.push_back({b.sessionName + "/" + b.name, text, "demo prompt"});
    }
    const SegmentSummary summary = segmentBundles(corpus, options);
    if (!summary.failed.empty()) {
        throw Error(ErrorKind::kInvalidArgument, "demo segmentation",
                    fmt::format("bundle {}: {}", summary.failed.front().bundle,
                                summary.failed.front().reason));
    }
    result.aligner = alignerName(options.aligner);
    std::vector<std::vector<analysis::TimedSpan>> refPhones, hypPhones, refWords, hypWords;
    for (std::size_t i = 0; i < bundles.size(); ++i) {
        const schema::Annotation aligned = corpus.hierarchy().readAnnotation(bundles[i].id);
        const double rate = bundles[i].sampleRate;
        refPhones.push_back(analysis::levelSpans(truth[i], "Phoneme", rate));
        hypPhones.push_back(analysis::levelSpans(aligned, "Phoneme", rate));
        refWords.push_back(analysis::levelSpans(truth[i], "Word", rate));
        hypWords.push_back(analysis::levelSpans(aligned, "Word", rate));
    }
    result.phoneBoundaries = analysis::compareBoundaries(refPhones, hypPhones);
    result.wordBoundaries = analysis::compareBoundaries(refWords, hypWords);
}

}  // namespace

DemoResult buildDemo(const DemoOptions& options, const DemoProgress& progress) {
    auto report = [&](const std::string& stage, std::size_t done, std::size_t total) {
        if (progress) progress(stage, done, total);
    };
    const std::vector<DemoSession> sessions = chosenSessions(options);
    std::vector<DemoItem> items = thesisItems();
    if (options.items > 0 && options.items < items.size()) items.resize(options.items);
    if (!findFestival()) {
        throw Error(ErrorKind::kNotFound, "demo",
                    "Festival is not installed (Debian packages festival, festvox-kallpc16k; "
                    "scripts/setup.sh installs them)");
    }

    DemoResult result;
    fs::create_directories(options.dir);
    clearPreviousDemo(options.dir);
    result.corpus = options.dir / "demo.prosodb";
    result.reportDir = options.dir / "report";
    db::Corpus corpus = db::Corpus::create(result.corpus);

    StageClock speech(result, "speech (Festival)");
    for (std::size_t s = 0; s < sessions.size(); ++s) {
        report("speech", s, sessions.size());
        schema::Session session;
        session.name = sessions[s].name;
        session.speakerName = "kal";
        session.condition = sessions[s].condition;
        session.repetition = sessions[s].repetition;
        corpus.sessions().addSession(session);
        std::vector<FestivalText> texts;
        for (const DemoItem& item : items) {
            if (options.bundles > 0 && s * items.size() + texts.size() >= options.bundles) break;
            texts.push_back({item.name, item.text, "thesis Appendix A: " + item.group});
        }
        FestivalImportOptions festival;
        festival.session = session.name;
        festival.speaker = "kal";
        festival.condition = session.condition;
        festival.controls = controlsFor(session.condition);
        festival.mediaDir = options.dir / "audio" / session.name;
        importFestival(corpus, texts, festival);
    }
    // Festival's kal_diphone is a male voice: `analyse` takes the formant ceiling from this.
    const schema::Speaker kal{0, "kal", R"({"sex":"m","voice":"Festival kal_diphone"})"};
    corpus.sessions().setSpeakerMetadata(std::span(&kal, 1), false);
    const std::vector<schema::Bundle> bundles = corpus.sessions().bundles();
    result.bundles = bundles.size();
    speech.done(fmt::format("{} bundles: {} prompts in {} sessions", bundles.size(), items.size(),
                            sessions.size()));

    const fitting::RigDefinition rigDefinition = loadRig("default");
    const fitting::FaceRig rig(rigDefinition);
    const fitting::Coarticulation model(loadVisemeTargets("default"));
    result.stressScale0 = model.table().stressScale[0];
    result.stressScale1 = model.table().stressScale[1];
    StageClock mocap(result,
                     "motion capture (SYNTHETIC: coarticulation, default rig, C3D, import, align)");
    std::vector<std::pair<schema::RowId, std::int64_t>> aligned;  // (aligned take, neutral frames)
    // Distances between the default rig's markers: mid upper to mid lower lip, nose tip to
    // chin, mouth corner to mouth corner.
    const std::vector<fitting::MarkerMeasure> measures = {
        fitting::parseMarkerMeasure("lip_aperture=sk:MUL,sk:MLL"),
        fitting::parseMarkerMeasure("jaw_opening=sk:NOSE,sk:CHIN"),
        fitting::parseMarkerMeasure("mouth_width=sk:LMTH,sk:RMTH")};
    for (std::size_t b = 0; b < bundles.size(); ++b) {
        const schema::Bundle& bundle = bundles[b];
        report("motion capture (synthetic)", b, bundles.size());
        const std::string where = fmt::format("bundle {}/{}", bundle.sessionName, bundle.name);
        try {
            const PhoneLabels phones = readBundlePhones(corpus, bundle.sessionName, bundle.name);
            checkPhoneLabels(phones, model);
            SynthMocapOptions synthOptions;
            synthOptions.condition = corpus.sessions().findSession(bundle.sessionName)->condition;
            synthOptions.noiseMm = options.noiseMm;
            synthOptions.seed = options.seed * 7919u + static_cast<unsigned>(b);
            const SynthMocap synth = synthesiseMocap(rig, model, phones.segments, synthOptions);
            const fs::path file =
                options.dir / "mocap" / bundle.sessionName / (bundle.name + ".c3d");
            fs::create_directories(file.parent_path());
            writeSyntheticC3d(file, synth);
            MocapImportOptions import;
            import.bundle = bundle.name;
            import.session = bundle.sessionName;
            import.offset = synth.take.audioOffset;
            const schema::MocapTake take = importMocap(corpus, file, import);
            AlignOptions align;
            align.noiseObject = synth.objectMarkers;
            align.neutralEnd = synth.neutralFrames;
            align.fillGaps = 12;
            const schema::RowId alignedId = alignTake(corpus, take.id, align).take.id;
            storeTakeMeasures(corpus, alignedId, measures);
            aligned.emplace_back(alignedId, synth.neutralFrames);
            ++result.takes;
        } catch (const Error& e) {
            throw e.within(where);
        }
    }
    mocap.done(fmt::format(
        "{} synthetic takes at 120 fps, {} mm noise, head motion, dropouts, a rigid object; "
        "head motion removed, noise estimated from the object; lip aperture, jaw opening, mouth "
        "width",
        result.takes, options.noiseMm));

    StageClock segmentation(result, "segmentation (hmm aligner, from the prompts)");
    report("segmentation", 0, bundles.size());
    segmentDemo(corpus, bundles, std::max(1, options.jobs), result);
    segmentation.done(fmt::format(
        "{} bundles segmented from their prompts; against Festival's timings {:.1f} % of phone "
        "and {:.1f} % of word boundaries within 20 ms",
        bundles.size(), 100 * result.phoneBoundaries.share(result.phoneBoundaries.within20ms),
        100 * result.wordBoundaries.share(result.wordBoundaries.within20ms)));

    StageClock fit(result, "calibration and fitting (lm)");
    for (std::size_t i = 0; i < aligned.size(); ++i) {
        report("fitting", i, aligned.size());
        FitOptions fitOptions;
        fitOptions.calibrate = aligned[i].second > 0;
        fitOptions.calibrateEnd = aligned[i].second;
        fitStoredTake(corpus, aligned[i].first, "default", fitOptions);
        ++result.fits;
    }
    fit.done(fmt::format("{} takes calibrated on their neutral stretch and fitted", result.fits));

    StageClock acoustics(result, "F0 and intensity");
    AnalyseOptions analyse;
    analyse.jobs = std::max(1, options.jobs);
    // The pitch range stays Praat's 75-600 Hz that the demo's F0 figures were made with; only
    // the formant ceiling is taken from the speaker's sex.
    analyse.pitchRangeGiven = true;
    const AnalyseReport analysed = analyseCorpus(
        corpus, analyse, [&](std::size_t done, std::size_t total, const std::string&) {
            report("F0 and intensity", done, total);
        });
    acoustics.done(fmt::format("{} tracks for {} bundles", analysed.written, analysed.bundles));

    // A stage of its own, so that stages.csv shows what formants cost.
    StageClock formants(result, "formants (Praat's Burg, ceiling from the speaker's sex)");
    analyse.f0 = analyse.intensity = false;
    analyse.formants = true;
    const AnalyseReport formantReport = analyseCorpus(
        corpus, analyse, [&](std::size_t done, std::size_t total, const std::string&) {
            report("formants", done, total);
        });
    result.formantCeiling = formantReport.speakers.empty()
                                ? analyse.formantSettings.ceiling
                                : formantReport.speakers.front().formantCeiling;
    formants.done(fmt::format("{} tracks (fm, bw) for {} bundles, formant ceiling {} Hz",
                              formantReport.written, formantReport.bundles, result.formantCeiling));

    StageClock compare(result, "AH0 vs AH1");
    report("comparison", 0, 1);
    analysis::ComparisonOptions compareOptions;
    compareOptions.tracks = {"f0", "intensity", "param:OPEN_JAW", "jaw_opening", "lip_aperture"};
    result.stress = analysis::compareGroups(
        result.corpus, {{"AH0", "Phoneme == AH0"}, {"AH1", "Phoneme == AH1"}}, compareOptions);
    compare.done(fmt::format("{} AH0 and {} AH1 segments", result.stress.groups[0].n,
                             result.stress.groups[1].n));

    StageClock vowels(result, "vowel space of AH0 and AH1 (F1, F2)");
    report("vowel space", 0, 1);
    measureDemoVowels(corpus, result);
    vowels.done(fmt::format("{} AH0/AH1 tokens; vowel centroid of {} vowels",
                            result.stressVowels.tokens.size(), result.centroidVowels));

    StageClock visemes(result, "viseme library and its leave-one-word-out evaluation");
    report("viseme library", 0, 1);
    analysis::VisemeLibraryOptions library;
    library.grouping = analysis::VisemeGrouping::kPhonemeStress;
    result.visemes = analysis::buildVisemeLibrary(result.corpus, library);
    analysis::VisemeEvaluationOptions evaluation;
    evaluation.targets = model.table();
    result.evaluationMatching = analysis::evaluateVisemeLibrary(result.corpus, library, evaluation);
    evaluation.stress = analysis::StressChoice::kOpposite;
    result.evaluationOpposite = analysis::evaluateVisemeLibrary(result.corpus, library, evaluation);
    visemes.done(fmt::format(
        "{} phoneme+stress groups; {} words predicted each from a library of the others",
        result.visemes.groups.size(), result.evaluationMatching.words.size()));
    return result;
}

}  // namespace prosodb::pipeline
