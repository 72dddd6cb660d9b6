// dsp/sphinx_features.cpp: sphinxbase's cmn.c (batch) and feat.c (1s_c_d_dd, edge padding).
#include "dsp/sphinx_features.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dsp/mfcc.h"
#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

FeatureMatrix sphinxDynamicFeatures(const FeatureMatrix& cepstra,
                                    const schema::AcousticFrontEnd& fe) {
    if (fe.feature != "1s_c_d_dd")
        throw Error(ErrorKind::kUnsupported, "feat.params", "feature type \"" + fe.feature + "\"");
    if (fe.cmn != "batch" && fe.cmn != "none")
        throw Error(ErrorKind::kUnsupported, "feat.params", "CMN \"" + fe.cmn + "\"");
    if (fe.varianceNormalise || (fe.agc != "none" && !fe.agc.empty()))
        throw Error(ErrorKind::kUnsupported, "feat.params", "variance normalisation or AGC");
    const int n = cepstra.frames, d = cepstra.dims;
    std::vector<double> c(cepstra.values.begin(), cepstra.values.end());
    if (fe.cmn == "batch" && n > 0) {
        for (int j = 0; j < d; ++j) {
            double mean = 0.0;
            for (int t = 0; t < n; ++t) mean += c[static_cast<std::size_t>(t * d + j)];
            mean /= n;
            for (int t = 0; t < n; ++t) c[static_cast<std::size_t>(t * d + j)] -= mean;
        }
    }
    FeatureMatrix out;
    out.frames = n;
    out.dims = 3 * d;
    out.firstTime = cepstra.firstTime;
    out.step = cepstra.step;
    out.values.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(out.dims));
    auto at = [&](int t, int j) {
        return static_cast<float>(c[static_cast<std::size_t>(std::clamp(t, 0, n - 1) * d + j)]);
    };
    for (int t = 0; t < n; ++t) {
        std::span<float> row = out.row(t);
        for (int j = 0; j < d; ++j) {
            // In float, as pocketsphinx's mfcc_t, so that the sums round as its do.
            row[static_cast<std::size_t>(j)] = at(t, j);
            row[static_cast<std::size_t>(d + j)] = at(t + 2, j) - at(t - 2, j);
            row[static_cast<std::size_t>(2 * d + j)] =
                (at(t + 3, j) - at(t - 1, j)) - (at(t + 1, j) - at(t - 3, j));
        }
    }
    return out;
}

FeatureMatrix computeSphinxFeatures(const Sound& sound, const schema::AcousticFrontEnd& fe) {
    if (std::fabs(sound.rateHz() - fe.sampleRateHz) > 1e-6)
        throw Error(ErrorKind::kInvalidArgument, "sound",
                    fmt::format("sample rate {} Hz is not the model's {} Hz", sound.rateHz(),
                                fe.sampleRateHz));
    return sphinxDynamicFeatures(computeMfcc(sound, mfccSettingsFor(fe)), fe);
}

}  // namespace prosodb::dsp
