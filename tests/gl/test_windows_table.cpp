// tests/windows/golden_scenes.txt (the Windows harness test's scene table, read by CMake) must stay the golden scenes
// of testScenes(): same names, files, cameras and lights, in the same order. No GL.
#include "../common/shared_scenes.h"
#include "gl_test.h"

#include <fstream>
#include <sstream>

using namespace breach::test;

TEST(WindowsGoldenTable, IsTheGoldenScenesOfTheGlTests) {
    std::ifstream in(std::string(BREACH_SOURCE_DIR) + "/tests/windows/golden_scenes.txt");
    ASSERT_TRUE(in) << "tests/windows/golden_scenes.txt is missing";
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string x; std::getline(ss, x, '|');) f.push_back(x);
        ASSERT_EQ(f.size(), 5u) << line;
        rows.push_back(f);
    }
    const std::vector<TestScene> golden = goldenScenes();
    ASSERT_EQ(rows.size(), golden.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        const TestScene& c = golden[i];
        const auto& f = rows[i];
        SCOPED_TRACE(c.name);
        EXPECT_EQ(f[0], c.name);
        EXPECT_EQ(f[2], c.path);
        EXPECT_EQ(f[3], c.camera);
        EXPECT_EQ(f[4], c.lights ? std::string(c.lights) : std::string("-"));
        const std::string located = c.locate(c.path);
        std::string resolved;
        if (f[1] == "synthetic") resolved = f[2];
        else if (f[1] == "assimp") resolved = "/usr/share/assimp/models/glTF2/" + f[2];
        else if (f[1] == "shared") resolved = breach::test::sharedScenePath(f[2]);
        else if (f[1] == "assets") resolved = std::string(BREACH_SOURCE_DIR) + "/assets/scenes/" + f[2];
        else ADD_FAILURE() << "unknown place " << f[1];
        if (!located.empty()) { // where the file is here, both name the same one
            EXPECT_EQ(resolved, located);
        }
    }
}
