// importers/sphinx_model_params.cpp: the Sphinx-3 parameter files of a model and its feat.params.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "importers/internal/sphinx_binary.h"
#include "schema/acoustic_model.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::AcousticModel;
using schema::AcousticModelKind;
using schema::Error;
using schema::ErrorKind;

namespace {

constexpr float kParamsVarianceFloor = 1e-4f;
constexpr float kParamsMixtureFloor = 1e-7f;
constexpr float kParamsTransitionFloor = 1e-4f;
constexpr std::int32_t kParamsMaxCount = 1 << 24;

void paramsCheck(const SphinxBytes& bytes,
                 std::int64_t value,
                 std::int64_t low,
                 std::int64_t high,
                 const char* what) {
    if (value < low || value > high)
        bytes.fail(fmt::format("{} {} is outside [{}, {}]", what, value, low, high));
}

struct ParamsGaussianFile {
    int codebooks = 0, streams = 0, densities = 0;
    std::vector<int> lengths;
    std::vector<float> values;
};

ParamsGaussianFile readGaussianFile(const std::filesystem::path& file) {
    SphinxBytes bytes(file);
    const bool checksum = readS3Header(bytes);
    ParamsGaussianFile g;
    g.codebooks = bytes.int32();
    paramsCheck(bytes, g.codebooks, 1, kParamsMaxCount, "codebook count");
    g.streams = bytes.int32();
    paramsCheck(bytes, g.streams, 1, 64, "feature stream count");
    g.densities = bytes.int32();
    paramsCheck(bytes, g.densities, 1, 1 << 16, "density count");
    std::int64_t block = 0;
    for (int i = 0; i < g.streams; ++i) {
        const std::int32_t length = bytes.int32();
        paramsCheck(bytes, length, 1, 1024, "stream length");
        g.lengths.push_back(length);
        block += length;
    }
    const std::size_t countAt = bytes.offset();
    const std::int32_t n = bytes.int32();
    if (static_cast<std::int64_t>(n) != block * g.codebooks * g.densities)
        bytes.failAt(countAt, fmt::format("{} values, {} codebooks × {} densities × {} expected", n,
                                          g.codebooks, g.densities, block));
    g.values = bytes.floats(static_cast<std::size_t>(n));
    finishS3File(bytes, checksum);
    return g;
}

}  // namespace

void readSphinxGaussians(const std::filesystem::path& meansFile,
                         const std::filesystem::path& variancesFile,
                         AcousticModel& model) {
    ParamsGaussianFile means = readGaussianFile(meansFile);
    ParamsGaussianFile vars = readGaussianFile(variancesFile);
    if (means.codebooks != vars.codebooks || means.densities != vars.densities ||
        means.lengths != vars.lengths)
        throw Error(ErrorKind::kParse, variancesFile.string(),
                    "its sizes differ from the means file's");
    if (means.codebooks == 1)
        model.kind = AcousticModelKind::kSemiContinuous;
    else if (means.codebooks == model.ciPhoneCount())
        model.kind = AcousticModelKind::kPtm;
    else if (means.codebooks == model.senones)
        model.kind = AcousticModelKind::kContinuous;
    else
        throw Error(ErrorKind::kUnsupported, meansFile.string(),
                    fmt::format("{} codebooks for {} CI phones and {} senones", means.codebooks,
                                model.ciPhoneCount(), model.senones));
    auto& g = model.gaussians;
    g.codebooks = means.codebooks;
    g.densities = means.densities;
    g.streamLengths = means.lengths;
    g.means = std::move(means.values);
    g.halfPrecisions.resize(vars.values.size());
    g.logNormalisers.clear();
    const double log2pi = std::log(2.0 * std::numbers::pi);
    std::size_t k = 0;
    for (int cb = 0; cb < g.codebooks; ++cb) {
        for (int s = 0; s < g.streams(); ++s) {
            for (int d = 0; d < g.densities; ++d) {
                double norm = 0.0;
                for (int i = 0; i < g.streamLengths[static_cast<std::size_t>(s)]; ++i, ++k) {
                    float v = vars.values[k];
                    if (!(v >= kParamsVarianceFloor)) v = kParamsVarianceFloor;  // NaN too.
                    norm -= 0.5 * (log2pi + std::log(static_cast<double>(v)));
                    g.halfPrecisions[k] = static_cast<float>(1.0 / (2.0 * v));
                }
                g.logNormalisers.push_back(static_cast<float>(norm));
            }
        }
    }
    model.senoneCodebook.assign(static_cast<std::size_t>(model.senones), 0);
    if (model.kind == AcousticModelKind::kContinuous) {
        for (int s = 0; s < model.senones; ++s)
            model.senoneCodebook[static_cast<std::size_t>(s)] = s;
    } else if (model.kind == AcousticModelKind::kPtm) {
        // A senone's codebook is its base phone's (pocketsphinx's sen2cimap).
        for (const auto& phone : model.modelPhones) {
            for (int senone : model.senoneSequences[static_cast<std::size_t>(phone.senoneSequence)])
                model.senoneCodebook[static_cast<std::size_t>(senone)] = phone.base;
        }
    }
}

namespace {

// pocketsphinx's sendump: NUL-terminated header strings, then per stream per density one byte per
// senone, -log(weight) in units of 2^10 × ln(1.0001) (logbase 1.0001, SENSCR_SHIFT 10).
void readSendump(const std::filesystem::path& file, AcousticModel& model) {
    SphinxBytes bytes(file);
    std::int32_t n = bytes.int32();
    if (n < 1 || n > 999) {
        bytes.setSwapped(true);
        bytes.seek(0);
        n = bytes.int32();
        if (n < 1 || n > 999) bytes.failAt(0, "not a sendump file (bad title length)");
    }
    int clusters = 0, streams = model.gaussians.streams(), densities = model.gaussians.densities;
    int senones = model.senones;
    bool first = true;
    for (int count = 0;; ++count) {
        if (!first) n = bytes.int32();
        first = false;
        if (n == 0) break;
        paramsCheck(bytes, n, 1, 4096, "header string length");
        if (count > 10000) bytes.fail("more than 10000 header strings");
        const std::uint8_t* text = bytes.take(static_cast<std::size_t>(n));
        const std::string s(reinterpret_cast<const char*>(text), static_cast<std::size_t>(n));
        auto value = [&](const char* key) {
            return std::atoi(s.c_str() + std::char_traits<char>::length(key));
        };
        if (s.rfind("cluster_count ", 0) == 0) clusters = value("cluster_count ");
        if (s.rfind("feature_count ", 0) == 0) streams = value("feature_count ");
        if (s.rfind("mixture_count ", 0) == 0) densities = value("mixture_count ");
        if (s.rfind("model_count ", 0) == 0) senones = value("model_count ");
    }
    if (clusters != 0)
        throw Error(ErrorKind::kUnsupported, file.string(),
                    "4-bit clustered mixture weights (cluster_count != 0)");
    const std::size_t at = bytes.offset();
    const std::int32_t rows = bytes.int32(), columns = bytes.int32();
    if (rows != model.gaussians.densities || columns != model.senones ||
        streams != model.gaussians.streams() || densities != model.gaussians.densities ||
        senones != model.senones)
        bytes.failAt(at, fmt::format("{} densities × {} senones × {} streams, the model has {} × "
                                     "{} × {}",
                                     rows, columns, streams, model.gaussians.densities,
                                     model.senones, model.gaussians.streams()));
    const int nStreams = model.gaussians.streams();
    const std::size_t nDens = static_cast<std::size_t>(rows);
    model.logMixtureWeights.assign(
        static_cast<std::size_t>(columns) * static_cast<std::size_t>(nStreams) * nDens, 0.0f);
    for (int f = 0; f < nStreams; ++f) {
        for (std::size_t d = 0; d < nDens; ++d) {
            const std::uint8_t* row = bytes.take(static_cast<std::size_t>(columns));
            for (int s = 0; s < columns; ++s) {
                const std::size_t k =
                    (static_cast<std::size_t>(s) * static_cast<std::size_t>(nStreams) +
                     static_cast<std::size_t>(f)) *
                        nDens +
                    d;
                model.logMixtureWeights[k] =
                    static_cast<float>(-1024.0 * std::log(1.0001) * row[s]);
            }
        }
    }
    if (bytes.remaining() != 0)
        bytes.fail(fmt::format("{} bytes after the mixture weights", bytes.remaining()));
}

void readMixtureWeights(const std::filesystem::path& file, AcousticModel& model) {
    SphinxBytes bytes(file);
    const bool checksum = readS3Header(bytes);
    const std::size_t at = bytes.offset();
    const std::int32_t senones = bytes.int32(), streams = bytes.int32(), comps = bytes.int32();
    const std::int32_t n = bytes.int32();
    if (senones != model.senones || streams != model.gaussians.streams() ||
        comps != model.gaussians.densities ||
        static_cast<std::int64_t>(n) != static_cast<std::int64_t>(senones) * streams * comps)
        bytes.failAt(at, fmt::format("{} senones × {} streams × {} densities ({} values) do not "
                                     "match the model",
                                     senones, streams, comps, n));
    std::vector<float> w = bytes.floats(static_cast<std::size_t>(n));
    finishS3File(bytes, checksum);
    const std::size_t nc = static_cast<std::size_t>(comps);
    for (std::size_t start = 0; start < w.size(); start += nc) {
        double sum = 0.0;
        for (std::size_t c = 0; c < nc; ++c) sum += std::max(0.0f, w[start + c]);
        double floored = 0.0;
        for (std::size_t c = 0; c < nc; ++c) {
            double v =
                sum > 0.0 ? std::max(0.0f, w[start + c]) / sum : 1.0 / static_cast<double>(nc);
            w[start + c] =
                static_cast<float>(std::max(v, static_cast<double>(kParamsMixtureFloor)));
            floored += w[start + c];
        }
        for (std::size_t c = 0; c < nc; ++c)
            w[start + c] = static_cast<float>(std::log(w[start + c] / floored));
    }
    model.logMixtureWeights = std::move(w);
}

}  // namespace

void readSphinxMixtureWeights(const std::filesystem::path& dir, AcousticModel& model) {
    std::error_code ec;
    if (std::filesystem::exists(dir / "sendump", ec))
        readSendump(dir / "sendump", model);
    else
        readMixtureWeights(dir / "mixture_weights", model);
}

void readSphinxTransitions(const std::filesystem::path& file, AcousticModel& model) {
    SphinxBytes bytes(file);
    const bool checksum = readS3Header(bytes);
    const std::size_t at = bytes.offset();
    const std::int32_t count = bytes.int32(), from = bytes.int32(), to = bytes.int32();
    const std::int32_t n = bytes.int32();
    const int states = model.emittingStates;
    if (count < static_cast<std::int32_t>(model.transitions.size()) || from != states ||
        to != states + 1 ||
        static_cast<std::int64_t>(n) != static_cast<std::int64_t>(count) * from * to)
        bytes.failAt(at,
                     fmt::format("{} matrices of {} × {} ({} values); the mdef needs {} of {} × {}",
                                 count, from, to, n, model.transitions.size(), states, states + 1));
    const float minusInf = -std::numeric_limits<float>::infinity();
    model.transitions.assign(static_cast<std::size_t>(count), {});
    for (auto& t : model.transitions) {
        t.states = states;
        std::vector<float> p = bytes.floats(static_cast<std::size_t>(from * to));
        t.logProb.assign(p.size(), minusInf);
        for (int i = 0; i < from; ++i) {
            float* row = p.data() + static_cast<std::size_t>(i * to);
            double sum = 0.0;
            for (int j = 0; j < to; ++j) sum += std::max(0.0f, row[j]);
            for (int j = 0; j < to; ++j) {
                double v = sum > 0.0 ? std::max(0.0f, row[j]) / sum : 0.0;
                // Sphinx floors the Bakis arcs (self, next, skip) even where they are zero.
                const bool bakis = j >= i && j - i < 3;
                if ((v > 0.0 || bakis) && v < kParamsTransitionFloor) v = kParamsTransitionFloor;
                if (v > 0.0)
                    t.logProb[static_cast<std::size_t>(i * to + j)] =
                        static_cast<float>(std::log(v));
            }
        }
    }
    finishS3File(bytes, checksum);
}

void readSphinxFeatParams(const std::filesystem::path& file, AcousticModel& model) {
    std::ifstream in(file);
    if (!in) throw Error(ErrorKind::kIo, file.string(), "cannot open the file");
    auto& fe = model.frontEnd;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        const std::string where = fmt::format("{}:{}", file.string(), lineNumber);
        std::istringstream fields(line);
        std::string key, value;
        if (!(fields >> key)) continue;
        if (key[0] != '-') throw Error(ErrorKind::kParse, where, "\"" + key + "\" is not -name");
        if (!(fields >> value)) throw Error(ErrorKind::kParse, where, key + " has no value");
        auto number = [&]() {
            char* end = nullptr;
            const double v = std::strtod(value.c_str(), &end);
            if (*end != 0 || !std::isfinite(v))
                throw Error(ErrorKind::kParse, where, key + " \"" + value + "\" is not a number");
            return v;
        };
        auto boolean = [&]() {
            if (value == "yes" || value == "true") return true;
            if (value == "no" || value == "false") return false;
            throw Error(ErrorKind::kParse, where, key + " \"" + value + "\" is not yes or no");
        };
        if (key == "-lowerf")
            fe.lowerHz = number();
        else if (key == "-upperf")
            fe.upperHz = number();
        else if (key == "-nfilt")
            fe.filters = static_cast<int>(number());
        else if (key == "-ncep")
            fe.cepstra = static_cast<int>(number());
        else if (key == "-transform")
            fe.transform = value;
        else if (key == "-lifter")
            fe.lifter = static_cast<int>(number());
        else if (key == "-feat")
            fe.feature = value;
        else if (key == "-cmn")
            fe.cmn = value;
        else if (key == "-agc")
            fe.agc = value;
        else if (key == "-varnorm")
            fe.varianceNormalise = boolean();
        else if (key == "-samprate")
            fe.sampleRateHz = number();
        else if (key == "-frate")
            fe.frameRateHz = number();
        else if (key == "-wlen")
            fe.windowSeconds = number();
        else if (key == "-nfft")
            fe.fftSize = static_cast<int>(number());
        else if (key == "-alpha")
            fe.preEmphasis = number();
        else if (key == "-unit_area")
            fe.unitArea = boolean();
        else if (key == "-round_filters")
            fe.roundFilters = boolean();
        else if (key == "-remove_noise")
            fe.removeNoise = boolean();
        else if (key == "-remove_dc")
            fe.removeDc = boolean();
        else if (key == "-lda" || key == "-mllr")
            throw Error(ErrorKind::kUnsupported, where, key + " transforms are not supported");
        else if (key == "-cmninit") {
            fe.cmnInit.clear();
            std::istringstream parts(value);
            for (std::string part; std::getline(parts, part, ',');) {
                value = part;
                fe.cmnInit.push_back(number());
            }
        } else if (key == "-svspec") {
            fe.subvectors.clear();
            std::istringstream groups(value);
            for (std::string group; std::getline(groups, group, '/');) {
                std::vector<int> dims;
                std::istringstream ranges(group);
                for (std::string range; std::getline(ranges, range, ',');) {
                    int a = 0, b = 0;
                    char dash = 0;
                    std::istringstream r(range);
                    if (!(r >> a))
                        throw Error(ErrorKind::kParse, where, "-svspec \"" + range + "\"");
                    b = a;
                    if (r >> dash && !(dash == '-' && r >> b))
                        throw Error(ErrorKind::kParse, where, "-svspec \"" + range + "\"");
                    if (a < 0 || b < a || b > 1023)
                        throw Error(ErrorKind::kParse, where, "-svspec range \"" + range + "\"");
                    for (int d = a; d <= b; ++d) dims.push_back(d);
                }
                fe.subvectors.push_back(dims);
            }
        }
    }
    if (!fe.subvectors.empty()) {
        std::vector<int> lengths;
        for (const auto& dims : fe.subvectors) lengths.push_back(static_cast<int>(dims.size()));
        if (lengths != model.gaussians.streamLengths)
            throw Error(ErrorKind::kParse, file.string(),
                        "-svspec does not match the streams of the means file");
    }
}

void readSphinxNoiseDict(const std::filesystem::path& file, AcousticModel& model) {
    std::ifstream in(file);
    if (!in) throw Error(ErrorKind::kIo, file.string(), "cannot open the file");
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream fields(line);
        std::string word, phone;
        if (!(fields >> word)) continue;
        if (!(fields >> phone) || model.phoneIndex(phone) < 0)
            throw Error(ErrorKind::kParse, fmt::format("{}:{}", file.string(), lineNumber),
                        "a noise word needs a known filler phone");
        model.noiseWords.emplace_back(word, phone);
    }
}

}  // namespace prosodb::importers
