// tests/importers/sphinx_model_test.cpp: pocketsphinx's en-us model read; damaged copies are
// kParse errors naming the place, never crashes.
#include "importers/sphinx_model.h"

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

namespace fs = std::filesystem;

#define PROSODB_SPHINX_MODEL_OR_SKIP(var)                  \
    const std::optional<fs::path> var = findSphinxModel(); \
    if (!var) GTEST_SKIP() << "needs the pocketsphinx-en-us model, which is not there"

const schema::AcousticModel& enUs(const fs::path& dir) {
    static const schema::AcousticModel model = readSphinxModel(dir);
    return model;
}

// A copy of the model directory in `to`, for damaging.
void copyModel(const fs::path& from, const fs::path& to) {
    for (const auto& entry : fs::directory_iterator(from))
        fs::copy_file(entry.path(), to / entry.path().filename());
}

std::vector<char> readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& file, const std::vector<char>& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The kind and message of the error reading `dir`, or kInvalidArgument with "" if it reads.
std::pair<schema::ErrorKind, std::string> modelErrorOf(const fs::path& dir) {
    try {
        readSphinxModel(dir);
    } catch (const schema::Error& e) {
        return {e.kind(), e.what()};
    }
    return {schema::ErrorKind::kInvalidArgument, ""};
}

TEST(SphinxModelTest, ReadsTheEnUsModelsPhonesSenonesAndCodebooks) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    const auto& m = enUs(*dir);
    EXPECT_EQ(m.kind, schema::AcousticModelKind::kPtm);
    EXPECT_EQ(m.ciPhoneCount(), 42);
    EXPECT_EQ(m.modelPhones.size(), 137095u);
    EXPECT_EQ(m.senones, 5126);
    EXPECT_EQ(m.ciSenones, 126);
    EXPECT_EQ(m.emittingStates, 3);
    EXPECT_GE(m.silence, 0);
    EXPECT_EQ(m.phones[static_cast<std::size_t>(m.silence)], "SIL");
    EXPECT_TRUE(m.filler[static_cast<std::size_t>(m.silence)]);
    EXPECT_FALSE(m.filler[static_cast<std::size_t>(m.phoneIndex("AH"))]);
    EXPECT_EQ(m.gaussians.codebooks, 42);
    EXPECT_EQ(m.gaussians.densities, 128);
    EXPECT_EQ(m.gaussians.streamLengths, (std::vector<int>{13, 13, 13}));
    EXPECT_EQ(m.transitions.size(), 42u);
    EXPECT_EQ(m.logMixtureWeights.size(), 5126u * 3u * 128u);
    EXPECT_EQ(m.noiseWords.size(), 5u);
}

TEST(SphinxModelTest, TakesTheFrontEndFromFeatParams) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    const auto& fe = enUs(*dir).frontEnd;
    EXPECT_DOUBLE_EQ(fe.lowerHz, 130.0);
    EXPECT_DOUBLE_EQ(fe.upperHz, 6800.0);
    EXPECT_EQ(fe.filters, 25);
    EXPECT_EQ(fe.transform, "dct");
    EXPECT_EQ(fe.lifter, 22);
    EXPECT_EQ(fe.feature, "1s_c_d_dd");
    EXPECT_EQ(fe.cmn, "batch");
    EXPECT_EQ(fe.subvectors.size(), 3u);
    EXPECT_EQ(fe.cmnInit.size(), 13u);
    EXPECT_DOUBLE_EQ(fe.sampleRateHz, 16000.0);
    EXPECT_DOUBLE_EQ(fe.windowSeconds, 0.025625);
}

TEST(SphinxModelTest, NormalisesEveryTransitionRowAndMixture) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    const auto& m = enUs(*dir);
    for (const auto& t : m.transitions) {
        for (int i = 0; i < t.states; ++i) {
            double sum = 0.0;
            for (int j = 0; j <= t.states; ++j) sum += std::exp(static_cast<double>(t.at(i, j)));
            EXPECT_NEAR(sum, 1.0, 1e-3);
            EXPECT_TRUE(std::isinf(t.at(i, 0)) || i == 0);  // Left to right.
        }
    }
    // sendump's quantised weights sum to about 1 (quantisation costs a few per cent).
    for (int senone : {0, 1000, 5125}) {
        for (int stream = 0; stream < 3; ++stream) {
            double sum = 0.0;
            for (int d = 0; d < 128; ++d) sum += std::exp(m.logMixtureWeight(senone, stream, d));
            EXPECT_NEAR(sum, 1.0, 0.1) << senone << " " << stream;
        }
    }
}

TEST(SphinxModelTest, FindsTriphonesAndBacksOffToTheCiPhone) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    const auto& m = enUs(*dir);
    const auto index = schema::buildTriphoneIndex(m);
    const int ah = m.phoneIndex("AH"), dh = m.phoneIndex("DH"), t = m.phoneIndex("T");
    const int p = schema::findModelPhone(m, index, ah, dh, t, schema::WordPosition::kEnd);
    ASSERT_GE(p, m.ciPhoneCount());
    const auto& phone = m.modelPhones[static_cast<std::size_t>(p)];
    EXPECT_EQ(phone.base, ah);
    EXPECT_EQ(phone.left, dh);
    EXPECT_EQ(phone.right, t);
    EXPECT_EQ(schema::findModelPhone(m, index, ah, -1, t, schema::WordPosition::kEnd), ah);
    // A PTM senone's codebook is its base phone's.
    const int senone = m.senoneSequences[static_cast<std::size_t>(phone.senoneSequence)][1];
    EXPECT_EQ(m.senoneCodebook[static_cast<std::size_t>(senone)], ah);
}

TEST(SphinxModelTest, AMissingDirectoryOrFileIsNotFound) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    testing::TempDir tmp;
    EXPECT_EQ(modelErrorOf(tmp / "absent").first, schema::ErrorKind::kNotFound);
    copyModel(*dir, tmp.path());
    fs::remove(tmp / "variances");
    const auto [kind, message] = modelErrorOf(tmp.path());
    EXPECT_EQ(kind, schema::ErrorKind::kNotFound);
    EXPECT_NE(message.find("variances"), std::string::npos) << message;
}

TEST(SphinxModelTest, EveryTruncationOfEveryFileIsAParseErrorNamingTheFile) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    testing::TempDir tmp;
    copyModel(*dir, tmp.path());
    for (const char* name : {"mdef", "means", "variances", "sendump", "transition_matrices"}) {
        const std::vector<char> whole = readBytes(*dir / name);
        for (double share : {0.0, 0.001, 0.3, 0.999}) {
            std::vector<char> cut(whole.begin(),
                                  whole.begin() + static_cast<std::ptrdiff_t>(
                                                      share * static_cast<double>(whole.size())));
            writeBytes(tmp / name, cut);
            const auto [kind, message] = modelErrorOf(tmp.path());
            EXPECT_EQ(kind, schema::ErrorKind::kParse) << name << " " << share << ": " << message;
            EXPECT_NE(message.find(name), std::string::npos) << message;
        }
        writeBytes(tmp / name, whole);
    }
}

TEST(SphinxModelTest, DamagedHeadersAndChecksumsAreParseErrors) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    testing::TempDir tmp;
    copyModel(*dir, tmp.path());
    const std::vector<char> means = readBytes(*dir / "means");
    std::vector<char> damaged = means;
    damaged[damaged.size() / 2] ^= 0x40;  // One value changed: the checksum no longer matches.
    writeBytes(tmp / "means", damaged);
    auto [kind, message] = modelErrorOf(tmp.path());
    EXPECT_EQ(kind, schema::ErrorKind::kParse);
    EXPECT_NE(message.find("checksum"), std::string::npos) << message;
    writeBytes(tmp / "means", means);

    std::vector<char> mdef = readBytes(*dir / "mdef");
    mdef[0] = 'X';
    writeBytes(tmp / "mdef", mdef);
    std::tie(kind, message) = modelErrorOf(tmp.path());
    EXPECT_EQ(kind, schema::ErrorKind::kParse);
    EXPECT_NE(message.find("BMDF"), std::string::npos) << message;
}

TEST(SphinxModelTest, RandomByteDamageNeverCrashes) {
    PROSODB_SPHINX_MODEL_OR_SKIP(dir);
    testing::TempDir tmp;
    copyModel(*dir, tmp.path());
    std::mt19937 random(19);
    for (const char* name : {"mdef", "transition_matrices", "sendump"}) {
        const std::vector<char> whole = readBytes(*dir / name);
        for (int trial = 0; trial < 6; ++trial) {
            std::vector<char> damaged = whole;
            // Damage near the start, where the counts and offsets are.
            const std::size_t span = std::min<std::size_t>(damaged.size(), 4096);
            for (int k = 0; k < 4; ++k)
                damaged[random() % span] = static_cast<char>(random() & 0xff);
            writeBytes(tmp / name, damaged);
            try {
                readSphinxModel(tmp.path());
            } catch (const schema::Error&) {
            }
        }
        writeBytes(tmp / name, whole);
    }
}

TEST(SphinxModelTest, ReadsATextMdef) {
    testing::TempDir tmp;
    std::ofstream(tmp / "mdef") << "0.3\n2 n_base\n1 n_tri\n9 n_state_map\n7 n_tied_state\n"
                                   "6 n_tied_ci_state\n2 n_tied_tmat\n#\n"
                                   "A - - - n/a 0 0 1 2 N\nSIL - - - filler 1 3 4 5 N\n"
                                   "A SIL SIL s n/a 0 6 1 2 N\n";
    // The other files are absent: the mdef is read first, then means is not found.
    const auto [kind, message] = modelErrorOf(tmp.path());
    EXPECT_EQ(kind, schema::ErrorKind::kNotFound);
    EXPECT_NE(message.find("means"), std::string::npos) << message;
}

}  // namespace
}  // namespace prosodb::importers
