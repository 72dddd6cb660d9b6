// tests/studio/face_corpus.h: a small corpus with synthetic motion capture, made once per test run
// by the steps of prosodb synth-mocap, import mocap, align and fit. Header-only: the studio test
// program globs only *_test.cpp files.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/pipeline/align_take.h"
#include "app/pipeline/fit_take.h"
#include "app/pipeline/import_audio.h"
#include "app/pipeline/import_mocap.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/synth_mocap.h"
#include "db/corpus.h"
#include "fitting/coarticulation.h"
#include "fitting/face_rig.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::testing {

// Three 0.9 s bundles of one session: "talk" with a raw take, its head-aligned take and an lm
// fit of that (with the head-pose correction, lm's default); "aligned" with a raw and an
// aligned take and no fit; "silent" with no take. One fit only: it is the slow step under the
// sanitizers. The take is "B AA1 M" between rests at 30 fps, with the synthesiser's default noise
// and head motion (seed 1) and frequent short dropouts.
struct FaceCorpus {
    std::filesystem::path file;
    schema::RowId talk = 0, aligned = 0, silent = 0;
    schema::RowId alignedTake = 0;  // talk's head-aligned take, the one fitted.
    schema::RowId fitId = 0;
    schema::RowId unfittedTake = 0;  // aligned's head-aligned take.
};

inline const FaceCorpus& faceCorpus() {
    static std::unique_ptr<TempDir> dir;
    static const FaceCorpus corpus = [] {
        namespace fs = std::filesystem;
        dir = std::make_unique<TempDir>();
        FaceCorpus out;
        out.file = *dir / "face.prosodb";
        db::Corpus c = db::Corpus::create(out.file);
        std::vector<fs::path> wavs;
        for (const char* name : {"talk", "aligned", "silent"}) {
            wavs.push_back(*dir / (std::string(name) + ".wav"));
            writeAudio(wavs.back(), sine(200, 16000, 16000 * 9 / 10), 16000, 1);
        }
        const std::vector<schema::Bundle> bundles =
            pipeline::importAudio(c, wavs, pipeline::AudioImportOptions{});
        out.talk = bundles[0].id;
        out.aligned = bundles[1].id;
        out.silent = bundles[2].id;

        const fitting::FaceRig rig(pipeline::loadRig("default"));
        const fitting::Coarticulation model(pipeline::loadVisemeTargets("default"));
        const std::vector<fitting::PhoneSegment> segments{{"", 0.0, 0.3},
                                                          {"B", 0.3, 0.38},
                                                          {"AA", 0.38, 0.58, 1},
                                                          {"M", 0.58, 0.66},
                                                          {"", 0.66, 0.9}};
        pipeline::SynthMocapOptions synthOptions;
        // 30 fps keeps the fit short under the sanitizers; dropouts are frequent and short, so
        // that 0.9 s has unseen markers.
        synthOptions.frameRate = 30.0;
        synthOptions.dropoutRate = 2.0;
        synthOptions.dropoutFrames = 3.0;
        const pipeline::SynthMocap synth =
            pipeline::synthesiseMocap(rig, model, segments, synthOptions);
        const fs::path c3d = *dir / "take.c3d";
        pipeline::writeSyntheticC3d(c3d, synth);
        pipeline::AlignOptions align;
        align.neutralEnd = synth.neutralFrames;
        align.noiseObject = synth.objectMarkers;
        for (const char* bundle : {"talk", "aligned"}) {
            pipeline::MocapImportOptions import;
            import.bundle = bundle;
            const schema::MocapTake raw = pipeline::importMocap(c, c3d, import);
            const pipeline::AlignResult result = pipeline::alignTake(c, raw.id, align);
            if (raw.bundleId == out.talk) out.alignedTake = result.take.id;
            if (raw.bundleId == out.aligned) out.unfittedTake = result.take.id;
        }
        out.fitId =
            pipeline::fitStoredTake(c, out.alignedTake, "default", pipeline::FitOptions{}).fit.id;
        return out;
    }();
    return corpus;
}

}  // namespace prosodb::testing
