// dsp/sphinx_features.h: Sphinx's feature vectors: cepstral mean normalisation, then cepstra with
// their deltas and delta-deltas (1s_c_d_dd), as pocketsphinx computes them over an utterance.
#pragma once

#include "dsp/feature_matrix.h"
#include "dsp/sound.h"
#include "schema/acoustic_model.h"

namespace prosodb::dsp {

// From cepstra (frames × ncep): CMN per frontEnd.cmn ("batch": the utterance's mean of each
// coefficient, c0 included, subtracted; "none"), then for "1s_c_d_dd" frames × 3 ncep values:
// c[t], c[t+2] - c[t-2], (c[t+3] - c[t-1]) - (c[t+1] - c[t-3]), the first and last frames
// repeated beyond the edges as pocketsphinx pads a whole utterance. Times are the cepstra's.
// kUnsupported for other feature types, "live" CMN, variance normalisation or AGC.
FeatureMatrix sphinxDynamicFeatures(const FeatureMatrix& cepstra,
                                    const schema::AcousticFrontEnd& frontEnd);

// computeMfcc with mfccSettingsFor(frontEnd), then sphinxDynamicFeatures. kInvalidArgument when
// the sound's rate is not the model's (frontEnd.sampleRateHz).
FeatureMatrix computeSphinxFeatures(const Sound& sound, const schema::AcousticFrontEnd& frontEnd);

}  // namespace prosodb::dsp
