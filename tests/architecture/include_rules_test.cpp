// tests/architecture/include_rules_test.cpp: the source tree keeps DESIGN.md §2's include rules,
// and the check finds each kind of breach.
#include "tests/support/include_rules.h"

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/temp_dir.h"

namespace prosodb::testing {
namespace {

// A tree holding one file with one include; the descriptions of what the check finds in it.
std::vector<std::string> violationsOf(const std::string& file, const std::string& includeLine) {
    TempDir root;
    std::filesystem::create_directories((root.path() / file).parent_path());
    std::ofstream(root.path() / file) << "// " << file << ": planted.\n#pragma once\n\n"
                                      << includeLine << "\n";
    std::vector<std::string> found;
    for (const IncludeViolation& v : checkIncludeRules(root.path())) found.push_back(describe(v));
    return found;
}

TEST(IncludeRulesTest, TheSourceTreeKeepsEveryRule) {
    const std::vector<IncludeViolation> violations = checkIncludeRules(PROSODB_SOURCE_DIR);
    std::string listed;
    for (const IncludeViolation& v : violations) listed += describe(v) + "\n";
    EXPECT_TRUE(violations.empty())
        << violations.size() << " includes break the rules of DESIGN.md §2:\n"
        << listed;
}

TEST(IncludeRulesTest, ALowerLayerIncludingASiblingIsFound) {
    EXPECT_EQ(violationsOf("dsp/planted.cpp", "#include \"db/corpus.h\""),
              std::vector<std::string>{
                  "dsp/planted.cpp:4: #include db/corpus.h: dsp may not depend on db"});
}

TEST(IncludeRulesTest, AnUpwardIncludeIsFound) {
    EXPECT_EQ(violationsOf("app/analysis/planted.h", "#include \"app/pipeline/demo.h\""),
              std::vector<std::string>{"app/analysis/planted.h:4: #include app/pipeline/demo.h: "
                                       "analysis may not depend on pipeline"});
}

TEST(IncludeRulesTest, TheCliIncludingTheStudioIsFound) {
    EXPECT_EQ(violationsOf("app/cli/planted.cpp", "#include \"app/studio/main_window.h\""),
              std::vector<std::string>{"app/cli/planted.cpp:4: #include app/studio/main_window.h: "
                                       "cli may not depend on studio"});
}

TEST(IncludeRulesTest, AnotherLayersInternalHeaderIsFound) {
    EXPECT_EQ(violationsOf("app/pipeline/planted.cpp", "#include \"db/internal/sqlite.h\""),
              std::vector<std::string>{"app/pipeline/planted.cpp:4: #include db/internal/sqlite.h: "
                                       "db/internal/ is private to db and its tests"});
}

TEST(IncludeRulesTest, ALayersOwnTestsMaySeeItsInternals) {
    EXPECT_TRUE(
        violationsOf("tests/db/planted_test.cpp", "#include \"db/internal/sqlite.h\"").empty());
    EXPECT_EQ(
        violationsOf("tests/app/planted_test.cpp", "#include \"db/internal/sqlite.h\"").size(), 1u);
}

TEST(IncludeRulesTest, AThirdPartyHeaderOutsideItsLayerIsFound) {
    EXPECT_EQ(violationsOf("importers/planted.cpp", "#include <sqlite3.h>"),
              std::vector<std::string>{
                  "importers/planted.cpp:4: #include sqlite3.h: sqlite3.h belongs to db alone"});
}

TEST(IncludeRulesTest, AThirdPartyHeaderInAPublicHeaderOfItsOwnLayerIsFound) {
    EXPECT_EQ(violationsOf("dsp/planted.h", "#include <fftw3.h>"),
              std::vector<std::string>{"dsp/planted.h:4: #include fftw3.h: fftw3.h stays out of "
                                       "dsp's public headers (use internal/)"});
    EXPECT_TRUE(violationsOf("dsp/internal/planted.h", "#include <fftw3.h>").empty());
}

TEST(IncludeRulesTest, QtOutsideTheChartsAndTheStudioIsFound) {
    EXPECT_EQ(
        violationsOf("app/pipeline/planted.cpp", "#include <QString>"),
        std::vector<std::string>{
            "app/pipeline/planted.cpp:4: #include QString: Qt only in app/charts and app/studio"});
    EXPECT_TRUE(violationsOf("app/studio/planted.cpp", "#include <QString>").empty());
}

TEST(IncludeRulesTest, AnIncludeThatIsNotRootRelativeIsFound) {
    EXPECT_EQ(violationsOf("importers/planted.cpp", "#include \"textgrid.h\""),
              std::vector<std::string>{
                  "importers/planted.cpp:4: #include textgrid.h: includes are root-relative "
                  "(schema/, dsp/, fitting/, db/, importers/, app/..., tests/)"});
}

TEST(IncludeRulesTest, EigenInALayerWithoutItIsFound) {
    EXPECT_EQ(violationsOf("db/planted.cpp", "#include <Eigen/Core>").size(), 1u);
    EXPECT_TRUE(violationsOf("fitting/planted.h", "#include <Eigen/Core>").empty());
}

}  // namespace
}  // namespace prosodb::testing
