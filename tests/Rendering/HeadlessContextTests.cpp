// Backend selection (names, NCL_GL, errors) and context creation through each backend.
#include <gtest/gtest.h>

#include "HeadlessContext.h"
#include "RenderingTestSupport.h"

namespace HeadlessContextTests {
    using namespace NCL::Rendering;

    GLBackend Resolve(std::string_view requested, const char* environment) {
        GLBackend out = GLBackend::Auto;
        const Status status = ResolveBackend(requested, environment, out);
        EXPECT_TRUE(status.IsOk()) << status.Message();
        return out;
    }

    TEST(BackendSelection, NamesRoundTrip) {
        for (GLBackend b : {GLBackend::Auto, GLBackend::EGLDevice, GLBackend::EGLSurfaceless, GLBackend::OSMesa}) {
            ASSERT_TRUE(ParseBackendName(BackendName(b)).has_value());
            EXPECT_EQ(*ParseBackendName(BackendName(b)), b);
        }
        EXPECT_EQ(BackendName(GLBackend::EGLSurfaceless), "egl-surfaceless");
    }

    TEST(BackendSelection, NamesAreCaseSensitiveAndExact) {
        EXPECT_FALSE(ParseBackendName("OSMesa").has_value());
        EXPECT_FALSE(ParseBackendName("egl").has_value());
        EXPECT_FALSE(ParseBackendName(" osmesa").has_value());
    }

    TEST(BackendSelection, EmptyNameMeansAuto) {
        EXPECT_EQ(HeadlessContextTests::Resolve("", nullptr), GLBackend::Auto);
    }

    TEST(BackendSelection, EnvironmentReplacesAuto) {
        EXPECT_EQ(HeadlessContextTests::Resolve("auto", "osmesa"), GLBackend::OSMesa);
        EXPECT_EQ(HeadlessContextTests::Resolve("", "egl-device"), GLBackend::EGLDevice);
    }

    TEST(BackendSelection, ExplicitNameBeatsEnvironment) {
        EXPECT_EQ(HeadlessContextTests::Resolve("egl-surfaceless", "osmesa"), GLBackend::EGLSurfaceless);
    }

    TEST(BackendSelection, EmptyEnvironmentIsIgnored) {
        EXPECT_EQ(HeadlessContextTests::Resolve("auto", ""), GLBackend::Auto);
    }

    TEST(BackendSelection, UnknownNameIsAnErrorListingValidNames) {
        GLBackend out = GLBackend::OSMesa;
        const Status status = ResolveBackend("vulkan", nullptr, out);
        ASSERT_FALSE(status.IsOk());
        EXPECT_NE(status.Message().find("'vulkan'"), std::string::npos) << status.Message();
        EXPECT_NE(status.Message().find("auto|egl-device|egl-surfaceless|osmesa"), std::string::npos) << status.Message();
        EXPECT_EQ(out, GLBackend::OSMesa);  // untouched
    }

    TEST(BackendSelection, UnknownEnvironmentValueNamesTheVariable) {
        GLBackend out = GLBackend::Auto;
        const Status status = ResolveBackend("auto", "glx", out);
        ASSERT_FALSE(status.IsOk());
        EXPECT_NE(status.Message().find("NCL_GL='glx'"), std::string::npos) << status.Message();
    }

    TEST(ContextCreation, UnknownBackendNameFailsWithoutTryingAny) {
        const HeadlessContextResult result = CreateHeadlessContext("metal", nullptr, {});
        EXPECT_EQ(result.context, nullptr);
        EXPECT_NE(result.status.Message().find("unknown GL backend 'metal'"), std::string::npos) << result.status.Message();
    }

    TEST(ContextCreation, AutoPicksAWorkingBackendAndReportsIt) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, "auto");
        const GLContextInfo& info = context->Info();
        EXPECT_NE(info.backend, GLBackend::Auto);
        EXPECT_GE(info.major * 10 + info.minor, 33);
        EXPECT_FALSE(info.renderer.empty());
        const std::string line = info.Describe();
        EXPECT_EQ(line.rfind(std::string(BackendName(info.backend)) + ": ", 0), 0u) << line;
        std::printf("auto chose %s\n", line.c_str());
    }

    TEST(ContextCreation, WhenEveryBackendFailsTheMessageNamesEachAndWhy) {
        HeadlessContextOptions missing;
        missing.eglLibrary = "libEGL-does-not-exist.so.1";
        missing.osmesaLibrary = "libOSMesa-does-not-exist.so.8";
        const HeadlessContextResult result = CreateHeadlessContext("auto", nullptr, missing);
        ASSERT_EQ(result.context, nullptr);
        const std::string& message = result.status.Message();
        EXPECT_NE(message.find("no OpenGL 3.3 core context (backend auto)"), std::string::npos) << message;
        EXPECT_NE(message.find("\n  egl-device: "), std::string::npos) << message;
        EXPECT_NE(message.find("\n  egl-surfaceless: "), std::string::npos) << message;
        EXPECT_NE(message.find("\n  osmesa: "), std::string::npos) << message;
        EXPECT_NE(message.find("libEGL-does-not-exist.so.1"), std::string::npos) << message;
        EXPECT_NE(message.find("libOSMesa-does-not-exist.so.8"), std::string::npos) << message;
    }

    TEST(ContextCreation, ExplicitBackendFailureNamesOnlyThatBackend) {
        HeadlessContextOptions missing;
        missing.osmesaLibrary = "/nonexistent/libOSMesa.so.8";
        const HeadlessContextResult result = CreateHeadlessContext("osmesa", "egl-device", missing);
        ASSERT_EQ(result.context, nullptr);
        const std::string& message = result.status.Message();
        EXPECT_NE(message.find("\n  osmesa: /nonexistent/libOSMesa.so.8"), std::string::npos) << message;
        EXPECT_EQ(message.find("egl-"), std::string::npos) << message;
    }

    TEST(ContextCreation, EnvironmentChoiceIsSaidInTheFailure) {
        HeadlessContextOptions missing;
        missing.osmesaLibrary = "/nonexistent/libOSMesa.so.8";
        const HeadlessContextResult result = CreateHeadlessContext("auto", "osmesa", missing);
        ASSERT_EQ(result.context, nullptr);
        EXPECT_NE(result.status.Message().find("(backend osmesa, from NCL_GL)"), std::string::npos) << result.status.Message();
    }

    class EachBackend : public testing::TestWithParam<const char*> {};

    TEST_P(EachBackend, CreatesACoreContextOfAtLeast33OrFailsWithAReason) {
        const char* name = GetParam();
        std::string why;
        auto context = RenderingTestSupport::TryCreate(name, why);
        if (!context) {
            EXPECT_NE(why.find(std::string("\n  ") + name + ": "), std::string::npos) << why;
            EXPECT_GT(why.size(), std::string(name).size() + 40) << "the reason is missing: " << why;
            if (RenderingTestSupport::BackendRequired(name)) {
                FAIL() << why;
            }
            GTEST_SKIP() << name << " unavailable here: " << why;
        }
        EXPECT_EQ(BackendName(context->Backend()), name);
        EXPECT_GE(context->Info().major * 10 + context->Info().minor, 33);
        GLint profile = 0;
        context->GL().glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
        EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << context->Info().version;
        std::printf("%s\n", context->Info().Describe().c_str());
    }

    TEST_P(EachBackend, ContextsCanBeCreatedAgainAfterDestruction) {
        const char* name = GetParam();
        for (int i = 0; i < 3; ++i) {
            NCL_CREATE_CONTEXT_OR_SKIP(context, name);
            EXPECT_EQ(context->GL().glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        }
    }

    INSTANTIATE_TEST_SUITE_P(Backends, EachBackend, testing::ValuesIn(RenderingTestSupport::kConcreteBackends),
                             [](const testing::TestParamInfo<const char*>& info) {
                                 std::string n = info.param;
                                 std::erase(n, '-');
                                 return n;
                             });
}  // namespace HeadlessContextTests
