// tests/app/platform/data_dir_test.cpp: where programs find the shipped rigs ($PROSODB_RIG_DIR,
// else beside their own bin directory).
#include "app/platform/data_dir.h"

#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "app/pipeline/rig_lookup.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::platform {
namespace {

// Sets $PROSODB_RIG_DIR for one test and puts back what was there.
class RigDirVariable {
public:
    explicit RigDirVariable(const std::string& value) {
        if (const char* old = std::getenv("PROSODB_RIG_DIR")) m_old = old;
        ::setenv("PROSODB_RIG_DIR", value.c_str(), 1);
    }
    ~RigDirVariable() {
        if (m_old)
            ::setenv("PROSODB_RIG_DIR", m_old->c_str(), 1);
        else
            ::unsetenv("PROSODB_RIG_DIR");
    }
    RigDirVariable(const RigDirVariable&) = delete;
    RigDirVariable& operator=(const RigDirVariable&) = delete;

private:
    std::optional<std::string> m_old;
};

TEST(DataDirTest, ExecutableDirIsThisTestProgramsDirectory) {
    const std::filesystem::path dir = executableDir();
    ASSERT_FALSE(dir.empty());
    EXPECT_TRUE(std::filesystem::exists(dir / "app_tests")) << dir;
}

TEST(DataDirTest, WithoutTheVariableTheRigsAreBesideTheBinDirectoryNotInTheSourceTree) {
    RigDirVariable unset("");
    const std::filesystem::path dir = shippedRigDir();
    EXPECT_EQ(dir, (executableDir() / ".." / "share" / "prosodb" / "rigs").lexically_normal());
    EXPECT_TRUE(std::filesystem::exists(dir / "default_rig.json"));
    EXPECT_TRUE(std::filesystem::exists(dir / "viseme_targets.json"));
    EXPECT_EQ(pipeline::defaultVisemeTargetsPath(), dir / "viseme_targets.json");
}

TEST(DataDirTest, TheVariableComesFirst) {
    testing::TempDir tmp;
    std::ofstream(tmp / "default_rig.json") << "{}";
    RigDirVariable set(tmp.path().string());
    EXPECT_EQ(shippedRigDir(), tmp.path());
    EXPECT_EQ(pipeline::defaultRigPath(), tmp / "default_rig.json");
}

TEST(DataDirTest, AVariableNamingAPlaceWithoutTheRigIsNotFoundNamingIt) {
    testing::TempDir tmp;
    RigDirVariable set(tmp.path().string());
    try {
        pipeline::loadRig("default");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kNotFound);
        EXPECT_NE(e.message().find(tmp.path().string()), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("PROSODB_RIG_DIR"), std::string::npos) << e.message();
    }
}

}  // namespace
}  // namespace prosodb::platform
