// The GL loader against a fake GetProcAddress: every name it is asked for, and what it does
// when some are missing.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "GLFunctions.h"

using NCL::Rendering::GLFunctions;

namespace GLFunctionsTests {
    // Resolves every name to a distinct non-null dummy, except those in `missing`.
    struct FakeDriver {
        std::set<std::string> missing;
        std::set<std::string> asked;
        static void* Resolve(const char* name, void* user) {
            auto* self = static_cast<FakeDriver*>(user);
            self->asked.insert(name);
            if (self->missing.count(name)) {
                return nullptr;
            }
            return reinterpret_cast<void*>(static_cast<std::uintptr_t>(0x1000 + self->asked.size()));
        }
    };
}

TEST(GLFunctions, LoadsEveryEntryWhenTheDriverHasThemAll) {
    GLFunctionsTests::FakeDriver driver;
    GLFunctions gl;
    const auto status = gl.Load(&GLFunctionsTests::FakeDriver::Resolve, &driver);
    EXPECT_TRUE(status.IsOk()) << status.Message();
    EXPECT_NE(gl.glClear, nullptr);
    EXPECT_NE(gl.glBlitFramebuffer, nullptr);
    EXPECT_NE(gl.glDebugMessageCallback, nullptr);
    EXPECT_GE(static_cast<int>(driver.asked.size()), GLFunctions::RequiredCount());
    EXPECT_TRUE(driver.asked.count("glReadPixels"));
}

TEST(GLFunctions, MissingRequiredFunctionsAreNamedInOrder) {
    GLFunctionsTests::FakeDriver driver;
    driver.missing = {"glGetStringi", "glBlitFramebuffer"};
    GLFunctions gl;
    const auto status = gl.Load(&GLFunctionsTests::FakeDriver::Resolve, &driver);
    ASSERT_FALSE(status.IsOk());
    EXPECT_EQ(status.Message(), "missing GL functions: glGetStringi, glBlitFramebuffer");
}

TEST(GLFunctions, MissingOptionalFunctionsAreLeftNullWithoutFailing) {
    GLFunctionsTests::FakeDriver driver;
    driver.missing = {"glDebugMessageCallback", "glObjectLabel"};
    GLFunctions gl;
    const auto status = gl.Load(&GLFunctionsTests::FakeDriver::Resolve, &driver);
    EXPECT_TRUE(status.IsOk()) << status.Message();
    EXPECT_EQ(gl.glDebugMessageCallback, nullptr);
    EXPECT_EQ(gl.glObjectLabel, nullptr);
}
