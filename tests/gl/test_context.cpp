// The headless context: GL 4.5 core, the extensions the library relies on, debug output that reports errors.
#include "gl_test.h"

#include "breach/gl/debug.h"
#include "breach/gl/loader.h"

#include <gtest/gtest-spi.h>

using namespace breach;
using namespace breach::test;

class Context : public GlTest {};

TEST_F(Context, IsCoreFourFive) {
    gl::ContextInfo info = gl::queryContextInfo();
    EXPECT_TRUE(info.major > 4 || (info.major == 4 && info.minor >= 5)) << info.version;
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    std::printf("GL %s | %s | indirect_parameters=%d shader_draw_parameters=%d bindless=%d\n", info.version.c_str(),
                info.renderer.c_str(), info.has("GL_ARB_indirect_parameters"), info.has("GL_ARB_shader_draw_parameters"),
                info.has("GL_ARB_bindless_texture"));
}

TEST_F(Context, CallCounterCountsEveryCall) {
    uint64_t before = gl::callCount();
    GLint v = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &v);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &v);
    EXPECT_EQ(gl::callCount() - before, 2u);
}

TEST_F(Context, DebugOutputReportsErrors) {
    // An invalid enum must reach the callback as an error; take it back out of the count so the fixture passes.
    uint64_t before = gl::debugErrorCount();
    ::testing::TestPartResultArray failures;
    {
        ::testing::ScopedFakeTestPartResultReporter reporter(
            ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
        glEnable(GL_TEXTURE_2D); // not a capability in core profile
    }
    EXPECT_EQ(gl::debugErrorCount(), before + 1);
    ASSERT_EQ(failures.size(), 1);
    EXPECT_NE(std::string(failures.GetTestPartResult(0).message()).find("GL error"), std::string::npos);
    errorsAtStart_ = gl::debugErrorCount();
}
