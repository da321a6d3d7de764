#pragma once
// A GLSL program from a vertex and a fragment shader, loaded from files (Assets/Shaders/) or
// given as source text. Compile and link errors come back as a status in the compiler's
// "file:line:column: message" form, whatever the driver's own log format:
//   Assets/Shaders/scene.frag:12:7: error: `colour' undeclared
#include <filesystem>
#include <string>
#include <string_view>

#include "GLFunctions.h"
#include "RenderStatus.h"

namespace NCL::Rendering {
    class OGLShader {
    public:
        // `gl` must outlive this object; its context must be current for every call, including
        // the destructor.
        explicit OGLShader(const GLFunctions& gl) : gl(gl) {}
        OGLShader(const OGLShader&) = delete;
        OGLShader& operator=(const OGLShader&) = delete;
        ~OGLShader() { Destroy(); }

        // Reads both files, then as LoadSource with the paths as names. A file that cannot be
        // read fails with "<path>: <strerror>". On any failure the previous program is kept.
        Status Load(const std::filesystem::path& vertexFile, const std::filesystem::path& fragmentFile);
        // Compiles and links; `vertexName` and `fragmentName` label the errors.
        Status LoadSource(std::string_view vertexSource, std::string_view vertexName, std::string_view fragmentSource,
                          std::string_view fragmentName);
        void Destroy();

        bool IsLoaded() const { return program != 0; }
        GLuint Program() const { return program; }
        void Bind() const { gl.glUseProgram(program); }
        // glGetUniformLocation; -1 for a uniform the program lacks (or the compiler removed).
        GLint Uniform(const char* name) const { return gl.glGetUniformLocation(program, name); }

    private:
        const GLFunctions& gl;
        GLuint program = 0;
    };

    // Rewrites a GLSL info log so that every message line reads "<name>:<line>[:<column>]: ...".
    // Understands Mesa ("0:12(7): error: ..."), NVIDIA ("0(12) : error C1008: ...") and the
    // Khronos reference / AMD / Intel form ("ERROR: 0:12: ..."); other lines get "<name>: "
    // prefixed. Empty lines are dropped; the result has no trailing newline.
    std::string FormatShaderLog(std::string_view log, std::string_view name);
}
