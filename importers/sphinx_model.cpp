// importers/sphinx_model.cpp: mdef, Gaussians, mixture weights, transition matrices, feat.params.
#include "importers/sphinx_model.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "importers/internal/sphinx_binary.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::AcousticModel;
using schema::Error;
using schema::ErrorKind;
using schema::ModelPhone;
using schema::WordPosition;

namespace {

constexpr std::int32_t kSphinxMdefNative = 0x46444d42;  // "BMDF" read little-endian.
constexpr std::int32_t kSphinxMdefOther = 0x424d4446;
constexpr int kSphinxMaxCount = 1 << 24;

void sphinxCheckCount(const SphinxBytes& bytes,
                      std::int64_t value,
                      std::int64_t low,
                      std::int64_t high,
                      const char* what) {
    if (value < low || value > high)
        bytes.fail(fmt::format("{} {} is outside [{}, {}]", what, value, low, high));
}

std::string sphinxReadText(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error(ErrorKind::kNotFound, file.string(), "no such model file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(ErrorKind::kIo, file.string(), "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// --- mdef -------------------------------------------------------------------------------------

void sphinxFinishPhones(AcousticModel& model) {
    model.silence = model.phoneIndex("SIL");
    if (model.emittingStates <= 0) throw Error(ErrorKind::kUnsupported, "mdef", "no states");
}

void readBinaryMdef(SphinxBytes& bytes, AcousticModel& model) {
    const std::int32_t magic = bytes.int32();
    if (magic == kSphinxMdefOther)
        bytes.setSwapped(true);
    else if (magic != kSphinxMdefNative)
        bytes.failAt(0, "not a binary mdef (no \"BMDF\" marker) nor a text mdef");
    const std::int32_t version = bytes.int32();
    if (version != 1) bytes.fail(fmt::format("binary mdef version {} is not 1", version));
    const std::int32_t descriptor = bytes.int32();
    sphinxCheckCount(bytes, descriptor, 0, 1 << 20, "format descriptor length");
    bytes.skip(static_cast<std::size_t>(descriptor));
    const std::int32_t nCi = bytes.int32(), nPhone = bytes.int32(), nEmit = bytes.int32();
    const std::int32_t nCiSen = bytes.int32(), nSen = bytes.int32(), nTmat = bytes.int32();
    const std::int32_t nSseq = bytes.int32(), nCtx = bytes.int32(), nTree = bytes.int32();
    bytes.int32();  // The silence phone id; found by name below, as pocketsphinx does.
    sphinxCheckCount(bytes, nCi, 1, 255, "CI phone count");
    sphinxCheckCount(bytes, nPhone, nCi, kSphinxMaxCount, "phone count");
    if (nEmit == 0)
        throw Error(ErrorKind::kUnsupported, bytes.name(),
                    "heterogeneous HMM topologies (n_emit_state 0) are not supported");
    sphinxCheckCount(bytes, nEmit, 1, 16, "emitting states per phone");
    sphinxCheckCount(bytes, nSen, 1, 65535, "senone count");
    sphinxCheckCount(bytes, nCiSen, 1, nSen, "CI senone count");
    sphinxCheckCount(bytes, nTmat, 1, kSphinxMaxCount, "transition matrix count");
    sphinxCheckCount(bytes, nSseq, 1, kSphinxMaxCount, "senone sequence count");
    if (nCtx != 3) throw Error(ErrorKind::kUnsupported, bytes.name(), "only triphone models");
    sphinxCheckCount(bytes, nTree, 0, kSphinxMaxCount, "CD tree size");
    model.emittingStates = nEmit;
    model.ciSenones = nCiSen;
    model.senones = nSen;
    const std::size_t namesStart = bytes.offset();
    for (int i = 0; i < nCi; ++i) model.phones.push_back(bytes.cString(64));
    const std::size_t namesLength = bytes.offset() - namesStart;
    bytes.seek(namesStart + ((namesLength + 3) & ~std::size_t{3}));
    bytes.skip(static_cast<std::size_t>(nTree) * 8);  // The tree: rebuilt as TriphoneIndex.
    model.filler.assign(static_cast<std::size_t>(nCi), false);
    model.modelPhones.resize(static_cast<std::size_t>(nPhone));
    for (int i = 0; i < nPhone; ++i) {
        const std::size_t at = bytes.offset();
        ModelPhone& p = model.modelPhones[static_cast<std::size_t>(i)];
        p.senoneSequence = bytes.int32();
        p.transitionMatrix = bytes.int32();
        const std::uint8_t* info = bytes.take(4);
        if (p.senoneSequence < 0 || p.senoneSequence >= nSseq)
            bytes.failAt(
                at, fmt::format("phone {}: senone sequence {} of {}", i, p.senoneSequence, nSseq));
        if (p.transitionMatrix < 0 || p.transitionMatrix >= nTmat)
            bytes.failAt(at, fmt::format("phone {}: transition matrix {} of {}", i,
                                         p.transitionMatrix, nTmat));
        if (i < nCi) {
            p.base = i;
            model.filler[static_cast<std::size_t>(i)] = info[0] != 0;
            continue;
        }
        if (info[0] > 3 || info[1] >= nCi || info[2] >= nCi || info[3] >= nCi)
            bytes.failAt(at, fmt::format("phone {}: position {} or contexts {} {} {} out of range",
                                         i, info[0], info[1], info[2], info[3]));
        p.position = static_cast<WordPosition>(info[0]);
        p.base = info[1];
        p.left = info[2];
        p.right = info[3];
    }
    const std::int32_t sseqSize = bytes.int32();
    if (static_cast<std::int64_t>(sseqSize) != static_cast<std::int64_t>(nSseq) * nEmit)
        bytes.fail(fmt::format("senone sequence table of {} entries, {} × {} expected", sseqSize,
                               nSseq, nEmit));
    model.senoneSequences.assign(static_cast<std::size_t>(nSseq), {});
    for (auto& seq : model.senoneSequences) {
        for (int s = 0; s < nEmit; ++s) {
            const std::uint16_t senone = bytes.uint16();
            if (senone >= nSen)
                bytes.fail(fmt::format("senone {} of {} in a senone sequence", senone, nSen));
            seq.push_back(senone);
        }
    }
    model.transitions.resize(static_cast<std::size_t>(nTmat));
}

WordPosition sphinxPosition(const std::string& text, const std::string& where) {
    if (text == "i") return WordPosition::kInternal;
    if (text == "b") return WordPosition::kBegin;
    if (text == "e") return WordPosition::kEnd;
    if (text == "s") return WordPosition::kSingle;
    throw Error(ErrorKind::kParse, where, "word position \"" + text + "\" is not b, e, i or s");
}

// The text mdef ("0.3" and counts, then one row per phone: base left right position attribute
// tmat states... N).
void readTextMdef(const std::string& text, const std::string& name, AcousticModel& model) {
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    std::map<std::string, long> counts;
    bool versionSeen = false;
    std::map<std::vector<int>, int> sequences;
    while (std::getline(in, line)) {
        ++lineNumber;
        const std::string where = fmt::format("{}:{}", name, lineNumber);
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::vector<std::string> f;
        for (std::string w; fields >> w;) f.push_back(w);
        if (f.empty()) continue;
        if (!versionSeen) {
            if (f[0] != "0.3")
                throw Error(ErrorKind::kParse, where, "text mdef version is not 0.3");
            versionSeen = true;
            continue;
        }
        if (f.size() == 2 && f[1].rfind("n_", 0) == 0) {
            counts[f[1]] = std::strtol(f[0].c_str(), nullptr, 10);
            continue;
        }
        if (f.size() < 8 || f.back() != "N")
            throw Error(ErrorKind::kParse, where, "a phone row needs 6 fields, states and N");
        const bool ci = f[1] == "-";
        ModelPhone p;
        if (ci) {
            p.base = static_cast<int>(model.phones.size());
            model.phones.push_back(f[0]);
            model.filler.push_back(f[4] == "filler");
        } else {
            p.base = model.phoneIndex(f[0]);
            p.left = model.phoneIndex(f[1]);
            p.right = model.phoneIndex(f[2]);
            if (p.base < 0 || p.left < 0 || p.right < 0)
                throw Error(ErrorKind::kParse, where, "a triphone of an unknown CI phone");
            p.position = sphinxPosition(f[3], where);
        }
        char* end = nullptr;
        p.transitionMatrix = static_cast<int>(std::strtol(f[5].c_str(), &end, 10));
        if (*end != 0 || p.transitionMatrix < 0 || p.transitionMatrix > kSphinxMaxCount)
            throw Error(ErrorKind::kParse, where, "transition matrix \"" + f[5] + "\"");
        std::vector<int> states;
        for (std::size_t i = 6; i + 1 < f.size(); ++i) {
            const long s = std::strtol(f[i].c_str(), &end, 10);
            if (*end != 0 || s < 0 || s > 65534)
                throw Error(ErrorKind::kParse, where, "senone \"" + f[i] + "\"");
            states.push_back(static_cast<int>(s));
        }
        if (model.modelPhones.empty()) model.emittingStates = static_cast<int>(states.size());
        if (static_cast<int>(states.size()) != model.emittingStates)
            throw Error(ErrorKind::kUnsupported, where, "heterogeneous HMM topologies");
        auto [it, added] =
            sequences.emplace(states, static_cast<int>(model.senoneSequences.size()));
        if (added) model.senoneSequences.push_back(states);
        p.senoneSequence = it->second;
        model.modelPhones.push_back(p);
        for (int s : states) model.senones = std::max(model.senones, s + 1);
    }
    if (model.phones.empty()) throw Error(ErrorKind::kParse, name, "a text mdef without phones");
    model.ciSenones = static_cast<int>(counts.count("n_tied_ci_state") ? counts["n_tied_ci_state"]
                                                                       : model.senones);
    int nTmat = 0;
    for (const ModelPhone& p : model.modelPhones) nTmat = std::max(nTmat, p.transitionMatrix + 1);
    model.transitions.resize(static_cast<std::size_t>(nTmat));
}

void readMdef(const std::filesystem::path& file, AcousticModel& model) {
    SphinxBytes bytes(file);
    if (bytes.size() >= 4) {
        const std::uint8_t* head = bytes.take(4);
        bytes.seek(0);
        if (head[0] == '0' && head[1] == '.' && head[2] == '3') {
            readTextMdef(sphinxReadText(file), file.string(), model);
            sphinxFinishPhones(model);
            return;
        }
    }
    readBinaryMdef(bytes, model);
    sphinxFinishPhones(model);
}

}  // namespace

// Defined in sphinx_model_params.cpp.
void readSphinxGaussians(const std::filesystem::path& meansFile,
                         const std::filesystem::path& variancesFile,
                         AcousticModel& model);
void readSphinxMixtureWeights(const std::filesystem::path& dir, AcousticModel& model);
void readSphinxTransitions(const std::filesystem::path& file, AcousticModel& model);
void readSphinxFeatParams(const std::filesystem::path& file, AcousticModel& model);
void readSphinxNoiseDict(const std::filesystem::path& file, AcousticModel& model);

AcousticModel readSphinxModel(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw Error(ErrorKind::kNotFound, dir.string(), "no such model directory");
    AcousticModel model;
    readMdef(dir / "mdef", model);
    readSphinxGaussians(dir / "means", dir / "variances", model);
    readSphinxMixtureWeights(dir, model);
    readSphinxTransitions(dir / "transition_matrices", model);
    if (std::filesystem::exists(dir / "feat.params", ec))
        readSphinxFeatParams(dir / "feat.params", model);
    if (std::filesystem::exists(dir / "noisedict", ec))
        readSphinxNoiseDict(dir / "noisedict", model);
    return model;
}

std::optional<std::filesystem::path> findSphinxModel() {
    std::error_code ec;
    if (const char* env = std::getenv("PROSODB_SPHINX_MODEL"); env != nullptr && *env != 0) {
        if (std::filesystem::is_directory(env, ec)) return std::filesystem::path(env);
        return std::nullopt;
    }
    const std::filesystem::path debian = "/usr/share/pocketsphinx/model/en-us/en-us";
    if (std::filesystem::is_regular_file(debian / "mdef", ec)) return debian;
    return std::nullopt;
}

}  // namespace prosodb::importers
