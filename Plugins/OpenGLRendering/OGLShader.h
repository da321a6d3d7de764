#pragma once
// A GLSL program from vertex, optional geometry and fragment shaders, from files or source text.
// Failures are Statuses naming file and line whatever the driver's log format
// ("scene.frag:12:7: error: ..."), "<path>: <strerror>" for an unreadable file, or
// "<vertex> + <fragment>: link failed" and the log; the program held before is kept.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include "GLFunctions.h"
#include "Status.h"

namespace NCL::Rendering {
    class OGLShader {
    public:
        // `gl` must outlive this object; its context must be current for every call, including
        // the destructor.
        explicit OGLShader(const GLFunctions& gl) : gl(gl) {}
        OGLShader(const OGLShader&) = delete;
        OGLShader& operator=(const OGLShader&) = delete;
        ~OGLShader() { Destroy(); }

        // Reads `directory`/`vertexFile`, `directory`/`fragmentFile` and, when `geometryFile` is
        // not empty, `directory`/`geometryFile`, then compiles and links them as LoadSource does
        // with the joined paths as names. Replaces the program held only on success.
        Status Load(const std::filesystem::path& directory, std::string_view vertexFile,
                    std::string_view fragmentFile, std::string_view geometryFile = {});
        // Compiles and links source text; the names label the errors. The geometry stage is
        // used when `geometrySource` is not empty. Replaces the program held only on success.
        Status LoadSource(std::string_view vertexSource, std::string_view vertexName, std::string_view fragmentSource,
                          std::string_view fragmentName, std::string_view geometrySource = {},
                          std::string_view geometryName = {});
        void Destroy();

        bool IsLoaded() const { return program != 0; }
        GLuint Program() const { return program; }
        void Bind() const { gl.glUseProgram(program); }
        // glGetUniformLocation, cached per program; -1 for a uniform the program lacks (or the
        // compiler removed), and for every name while nothing is loaded.
        GLint Uniform(const char* name) const;

    private:
        struct StageSource {
            GLenum stage;
            std::string_view source;
            std::string_view name;
        };
        // Stages in pipeline order (vertex, geometry, fragment).
        Status Build(std::span<const StageSource> stages);

        const GLFunctions& gl;
        GLuint program = 0;
        mutable std::unordered_map<std::string, GLint> uniforms;
    };

    // Rewrites a GLSL info log so that every line that carries a source location reads
    // "<name>:<line>[:<column>]: <message>", the column only where the driver gives one (Mesa).
    // A severity the driver puts before the location ("ERROR: 0:12: x") becomes "error: " /
    // "warning: " after it. Other lines get "<name>: " prefixed. Empty lines are dropped and
    // trailing blanks trimmed; the result has no trailing newline.
    std::string FormatShaderLog(std::string_view log, std::string_view name);
}
