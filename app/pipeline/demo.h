// app/pipeline/demo.h: builds the demo corpus (the thesis's prosody study) step by step, as a user
// would.
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/analysis/boundary_agreement.h"
#include "app/analysis/group_comparison.h"
#include "app/analysis/viseme_evaluation.h"
#include "app/analysis/viseme_library.h"
#include "app/analysis/vowel_space.h"

namespace prosodb::pipeline {

struct DemoOptions {
    std::filesystem::path dir = "demo";  // Holds demo.prosodb, audio/, mocap/ and report/.
    std::size_t items = 0;               // The first N prompts of Appendix A; 0: all of them.
    std::vector<std::string> sessions;   // Names from thesisSessions(); empty: all six.
    // A large corpus of the same shape instead: this many bundles, the prompts repeated in as
    // many sessions as it takes (conditions in the thesis's order, repetitions counted up).
    // 0: the thesis's corpus. Excludes `items` and `sessions`.
    std::size_t bundles = 0;
    unsigned seed = 1;     // Motion-capture noise, dropouts and head motion.
    double noiseMm = 0.2;  // Synthetic marker noise per axis, mm.
    int jobs = 1;          // Bundles analysed at once (F0, intensity).
};

// What one stage did and how long it took (wall clock).
struct DemoStage {
    std::string name;
    double seconds = 0.0;
    std::string summary;
};

struct DemoResult {
    std::filesystem::path corpus;
    std::filesystem::path reportDir;
    std::vector<DemoStage> stages;
    std::size_t bundles = 0;
    std::size_t takes = 0;  // Synthetic takes imported (their aligned takes not counted).
    std::size_t fits = 0;
    // The demo's audio segmented from its prompts by the default aligner, scored against
    // Festival's own timings (the truth, as the synthesiser made the speech): Phoneme boundaries
    // (each a phone's; pauses are not phonemes) and Word boundaries.
    std::string aligner;
    analysis::BoundaryAgreement phoneBoundaries;
    analysis::BoundaryAgreement wordBoundaries;
    analysis::Comparison stress;  // "Phoneme == AH0" vs "Phoneme == AH1".
    double stressScale0 = 0.0;    // The synthesiser's stress factors on unstressed and stressed
    double stressScale1 =
        0.0;  // vowels' deviation from rest: the effect the comparison should find.
    // F1 and F2 (track fm, Hz, at the temporal midpoint) of "Phoneme =~ '^AH[01]$'" grouped by
    // phoneme and stress, as `prosodb vowels CORPUS "Phoneme =~ '^AH[01]$'" --by phoneme+stress`
    // measures them; and the centroid of the corpus's vowel space: the mean over its vowel
    // phonemes (Phoneme labels with a stress digit, the digit stripped) of their mean F1 and F2,
    // each vowel counted once however frequent. NaN without vowels.
    analysis::VowelSpace stressVowels;
    double formantCeiling = 0.0;  // Hz, what the formants were analysed with (speaker kal's).
    double vowelCentroidF1 = NAN, vowelCentroidF2 = NAN;  // Hz.
    std::size_t centroidVowels = 0;                       // Vowel phonemes averaged.
    analysis::VisemeLibrary visemes;  // Per phoneme and stress, from every Phoneme of the corpus.
    // Leave one word out, predicting vowels from the library group of their own stress and
    // from that of the other stress.
    analysis::VisemeEvaluation evaluationMatching;
    analysis::VisemeEvaluation evaluationOpposite;
};

// (stage, done, total): called between steps from the calling thread.
using DemoProgress =
    std::function<void(const std::string& stage, std::size_t done, std::size_t total)>;

// Replaces what an earlier demo left in `dir` (demo.prosodb, audio/, mocap/, report/; nothing
// else), then: creates the corpus with the thesis's hierarchy; synthesises every prompt in each
// session with Festival, the session's speaking condition rendered by Festival's controls;
// synthesises a motion-capture take per bundle from its Phoneme timings with the default rig
// (SYNTHETIC, so marked in each C3D and in every message), writes it as C3D and imports it;
// removes head motion and estimates the noise from the rigid object; calibrates the rig on the
// take's neutral stretch and fits it (lm); segments every bundle's audio from its prompt with
// the default aligner (replacing Festival's timings, which the synthetic capture followed, and
// scoring the aligner against them); gives speaker kal (Festival's kal_diphone) sex m, computes
// F0 and intensity, then formants (the ceiling from the speaker's sex: 5000 Hz); compares AH0
// with AH1 and measures their vowel space against the corpus's vowel centroid;
// and builds a viseme library per phoneme and stress with its leave-one-word-out evaluation.
// Each step is its own transaction. kNotFound when Festival is not installed; errors of the
// steps otherwise, with the bundle they concern.
DemoResult buildDemo(const DemoOptions& options, const DemoProgress& progress = {});

}  // namespace prosodb::pipeline
