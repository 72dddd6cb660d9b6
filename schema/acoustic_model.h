// schema/acoustic_model.h: a CMU Sphinx HMM acoustic model (PTM, semi-continuous or continuous).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::schema {

// Where a phone sits in its word, as Sphinx's mdef numbers it (b, e, i, s).
enum class WordPosition : std::uint8_t {
    kInternal = 0,
    kBegin = 1,
    kEnd = 2,
    kSingle = 3,
};

// The front end the model was trained with: feat.params over sphinxbase's defaults. The MFCC
// computation (dsp/mfcc.h) takes its settings from this.
struct AcousticFrontEnd {
    double sampleRateHz = 16000.0;
    double frameRateHz = 100.0;       // Frames per second.
    double windowSeconds = 0.025625;  // Hamming window (410 samples at 16 kHz).
    int fftSize = 512;
    double preEmphasis = 0.97;
    double lowerHz = 133.33334;  // Mel filter bank edges, Hz.
    double upperHz = 6855.4976;
    int filters = 40;
    int cepstra = 13;
    std::string transform = "legacy";  // "legacy", "dct" or "htk".
    int lifter = 0;                    // Sinusoidal lifter length; 0 = none.
    bool unitArea = true;              // Mel filters of unit area.
    bool roundFilters = true;          // Filter edges rounded to DFT bins.
    bool removeDc = false;
    // Spectral subtraction of the noise in the mel energies (-remove_noise): sphinxbase's
    // default, though feat.params rarely says; off here unless feat.params asks for it.
    bool removeNoise = false;
    std::string feature = "1s_c_d_dd";  // Cepstra, deltas, delta-deltas in one stream.
    // Feature dimensions of each scoring stream ("-svspec 0-12/13-25/26-38"); empty = one stream
    // of the whole vector.
    std::vector<std::vector<int>> subvectors;
    std::string cmn = "batch";  // "none", "batch" (utterance mean) or "live".
    std::vector<double> cmnInit;
    bool varianceNormalise = false;
    std::string agc = "none";
};

// A context-dependent phone (or a CI phone: left = right = -1), indices into
// AcousticModel::phones.
struct ModelPhone {
    int base = 0;
    int left = -1;
    int right = -1;
    WordPosition position = WordPosition::kInternal;
    int senoneSequence = 0;    // Index into AcousticModel::senoneSequences.
    int transitionMatrix = 0;  // Index into AcousticModel::transitions.
};

// A left-to-right HMM of `states` emitting states: log transition probabilities (natural log)
// from each emitting state to each state, the last column being the exit; -inf where there is
// no arc. Rows are normalised and floored as Sphinx floors them (tmatfloor 1e-4).
struct TransitionMatrix {
    int states = 0;
    std::vector<float> logProb;  // states × (states + 1), row-major.

    float at(int from, int to) const {
        return logProb[static_cast<std::size_t>(from) * static_cast<std::size_t>(states + 1) +
                       static_cast<std::size_t>(to)];
    }
};

// The Gaussian codebooks, for every codebook, stream and density (`dims` values each, streams
// concatenated): means, the precision term 1/(2 variance) (variances floored at 1e-4), and the
// log normaliser -0.5 × Σ ln(2π variance). A density's log value at x is
// logNormaliser - Σ (x - mean)² × halfPrecision.
struct GaussianCodebooks {
    int codebooks = 0;
    int densities = 0;
    std::vector<int> streamLengths;     // Dimensions of each stream.
    std::vector<float> means;           // [codebook][stream][density][dim].
    std::vector<float> halfPrecisions;  // Same layout.
    std::vector<float> logNormalisers;  // [codebook][stream][density].

    int streams() const { return static_cast<int>(streamLengths.size()); }
    int totalLength() const {
        int n = 0;
        for (int length : streamLengths) n += length;
        return n;
    }
};

enum class AcousticModelKind {
    kPtm,             // Phonetically tied mixtures: one codebook per CI phone.
    kSemiContinuous,  // One codebook shared by every senone.
    kContinuous,      // One codebook per senone.
};

struct AcousticModel {
    AcousticModelKind kind = AcousticModelKind::kPtm;
    std::vector<std::string> phones;  // CI phone names ("AA", ..., "SIL", "+NSN+").
    std::vector<bool> filler;         // Per CI phone: a filler (silence, noise).
    int silence = -1;                 // The CI phone "SIL", or -1.
    int emittingStates = 3;           // Per phone.
    int ciSenones = 0;                // Senones 0..ciSenones-1 belong to the CI phones.
    int senones = 0;
    // Per CI phone i, ciPhones[i]; the triphones follow in mdef order.
    std::vector<ModelPhone> modelPhones;
    std::vector<std::vector<int>> senoneSequences;  // Senone ids per emitting state.
    std::vector<TransitionMatrix> transitions;
    GaussianCodebooks gaussians;
    std::vector<int> senoneCodebook;  // Per senone, its codebook.
    // Per senone, per stream, per density: natural-log mixture weight
    // ([senone][stream][density], densities × streams per senone).
    std::vector<float> logMixtureWeights;
    AcousticFrontEnd frontEnd;
    // noisedict: word -> filler phone ("<sil>" -> "SIL").
    std::vector<std::pair<std::string, std::string>> noiseWords;

    // Index of a CI phone by name (case-sensitive), or -1.
    int phoneIndex(std::string_view name) const {
        for (std::size_t i = 0; i < phones.size(); ++i)
            if (phones[i] == name) return static_cast<int>(i);
        return -1;
    }
    int ciPhoneCount() const { return static_cast<int>(phones.size()); }
    float logMixtureWeight(int senone, int stream, int density) const {
        return logMixtureWeights[(static_cast<std::size_t>(senone) *
                                      static_cast<std::size_t>(gaussians.streams()) +
                                  static_cast<std::size_t>(stream)) *
                                     static_cast<std::size_t>(gaussians.densities) +
                                 static_cast<std::size_t>(density)];
    }
};

// The model's triphones by (base, left, right, position), for findModelPhone.
struct TriphoneIndex {
    std::vector<std::uint64_t> keys;  // Sorted.
    std::vector<int> phones;          // modelPhones index per key.
};
TriphoneIndex buildTriphoneIndex(const AcousticModel& model);
// The model phone of CI phone `base` between `left` and `right` (CI phones; -1 for none) at a word
// position, backing off as pocketsphinx does: fillers as contexts become silence; the exact
// triphone; else another word position; else with a word-edge context replaced by silence; else
// the CI phone. Returns an index into model.modelPhones (base itself for the CI phone).
int findModelPhone(const AcousticModel& model,
                   const TriphoneIndex& index,
                   int base,
                   int left,
                   int right,
                   WordPosition position);

}  // namespace prosodb::schema
