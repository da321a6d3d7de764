#include "OGLShader.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <utility>
#include <vector>

namespace NCL::Rendering {
    namespace {
        Status ReadText(const std::filesystem::path& path, std::string& out) {
            errno = 0;
            std::FILE* f = std::fopen(path.c_str(), "rb");
            if (!f) {
                return Status::Error(path.string() + ": " + std::strerror(errno ? errno : ENOENT));
            }
            out.clear();
            char buffer[4096];
            size_t n = 0;
            while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
                out.append(buffer, n);
            }
            const bool failed = std::ferror(f) != 0;
            const int err = errno ? errno : EIO;
            std::fclose(f);
            if (failed) {
                return Status::Error(path.string() + ": " + std::strerror(err));
            }
            return Status::Ok();
        }

        std::string InfoLog(const GLFunctions& gl, GLuint object, bool isProgram) {
            GLint length = 0;
            (isProgram ? gl.glGetProgramiv : gl.glGetShaderiv)(object, GL_INFO_LOG_LENGTH, &length);
            if (length <= 1) {
                return "";
            }
            std::vector<GLchar> text(static_cast<size_t>(length) + 1, '\0');
            (isProgram ? gl.glGetProgramInfoLog : gl.glGetShaderInfoLog)(object, length, nullptr, text.data());
            return std::string(text.data());
        }

        const char* StageName(GLenum stage) {
            switch (stage) {
                case GL_VERTEX_SHADER: return "vertex";
                case GL_GEOMETRY_SHADER: return "geometry";
                case GL_FRAGMENT_SHADER: return "fragment";
                default: return "shader";
            }
        }

        // The digits at `s[i]`, advancing `i`; empty when there are none.
        std::string_view ReadDigits(std::string_view s, size_t& i) {
            const size_t start = i;
            while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
                ++i;
            }
            return s.substr(start, i - start);
        }

        void SkipBlanks(std::string_view s, size_t& i) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) {
                ++i;
            }
        }

        struct Location {
            std::string_view line;
            std::string_view column;    // empty unless the driver gave one
            std::string_view severity;  // "error: " / "warning: " when it came before the place
            std::string_view message;
        };

        // Finds the source place in one log line (<string> is the source-string index, ignored):
        //   Mesa:       "<string>:<line>(<column>): <message>"
        //   NVIDIA:     "<string>(<line>) : <message>"
        //   reference:  "ERROR: <string>:<line>: <message>" (or "WARNING: ")
        bool ParseLocation(std::string_view text, Location& out) {
            size_t i = 0;
            SkipBlanks(text, i);
            std::string_view severity;
            for (const auto& [tag, kind] : {std::pair{std::string_view("ERROR:"), std::string_view("error: ")},
                                            std::pair{std::string_view("WARNING:"), std::string_view("warning: ")}}) {
                if (text.substr(i, tag.size()) == tag) {
                    severity = kind;
                    i += tag.size();
                    SkipBlanks(text, i);
                    break;
                }
            }
            if (ReadDigits(text, i).empty() || i >= text.size()) {
                return false;
            }
            std::string_view line;
            std::string_view column;
            if (text[i] == ':') {
                ++i;
                line = ReadDigits(text, i);
                if (line.empty()) {
                    return false;
                }
                if (i < text.size() && text[i] == '(') {
                    ++i;
                    column = ReadDigits(text, i);
                    if (column.empty() || i >= text.size() || text[i] != ')') {
                        return false;
                    }
                    ++i;
                }
            } else if (text[i] == '(') {
                ++i;
                line = ReadDigits(text, i);
                if (line.empty() || i >= text.size() || text[i] != ')') {
                    return false;
                }
                ++i;
            } else {
                return false;
            }
            SkipBlanks(text, i);
            if (i >= text.size() || text[i] != ':') {
                return false;
            }
            ++i;
            SkipBlanks(text, i);
            out = {line, column, severity, text.substr(i)};
            return true;
        }
    }

    std::string FormatShaderLog(std::string_view log, std::string_view name) {
        std::string out;
        size_t start = 0;
        while (start < log.size()) {
            size_t end = log.find('\n', start);
            if (end == std::string_view::npos) {
                end = log.size();
            }
            std::string_view text = log.substr(start, end - start);
            start = end + 1;
            while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t' ||
                                     text.back() == '\0')) {
                text.remove_suffix(1);
            }
            if (text.find_first_not_of(" \t") == std::string_view::npos) {
                continue;
            }
            if (!out.empty()) {
                out += '\n';
            }
            out.append(name);
            Location place;
            if (ParseLocation(text, place)) {
                out += ':';
                out.append(place.line);
                if (!place.column.empty()) {
                    out += ':';
                    out.append(place.column);
                }
                out += ": ";
                out.append(place.severity);
                out.append(place.message);
            } else {
                out += ": ";
                out.append(text);
            }
        }
        return out;
    }

    Status OGLShader::Load(const std::filesystem::path& directory, std::string_view vertexFile,
                           std::string_view fragmentFile, std::string_view geometryFile) {
        const std::filesystem::path vertexPath = directory / vertexFile;
        const std::filesystem::path fragmentPath = directory / fragmentFile;
        const std::filesystem::path geometryPath = geometryFile.empty() ? std::filesystem::path() : directory / geometryFile;
        const std::string vertexName = vertexPath.string();
        const std::string fragmentName = fragmentPath.string();
        const std::string geometryName = geometryPath.string();

        std::string vertexSource;
        std::string fragmentSource;
        std::string geometrySource;
        if (Status read = ReadText(vertexPath, vertexSource); !read) {
            return read;
        }
        if (!geometryFile.empty()) {
            if (Status read = ReadText(geometryPath, geometrySource); !read) {
                return read;
            }
        }
        if (Status read = ReadText(fragmentPath, fragmentSource); !read) {
            return read;
        }
        std::vector<StageSource> stages{{GL_VERTEX_SHADER, vertexSource, vertexName}};
        if (!geometryFile.empty()) {
            // Present even when the file is empty: the compiler then reports it by name.
            stages.push_back({GL_GEOMETRY_SHADER, geometrySource, geometryName});
        }
        stages.push_back({GL_FRAGMENT_SHADER, fragmentSource, fragmentName});
        return Build(stages);
    }

    Status OGLShader::LoadSource(std::string_view vertexSource, std::string_view vertexName,
                                 std::string_view fragmentSource, std::string_view fragmentName,
                                 std::string_view geometrySource, std::string_view geometryName) {
        std::vector<StageSource> stages{{GL_VERTEX_SHADER, vertexSource, vertexName}};
        if (!geometrySource.empty()) {
            stages.push_back({GL_GEOMETRY_SHADER, geometrySource, geometryName});
        }
        stages.push_back({GL_FRAGMENT_SHADER, fragmentSource, fragmentName});
        return Build(stages);
    }

    Status OGLShader::Build(std::span<const StageSource> stages) {
        std::vector<GLuint> shaders;
        auto deleteShaders = [&] {
            for (const GLuint shader : shaders) {
                gl.glDeleteShader(shader);
            }
            shaders.clear();
        };
        for (const StageSource& st : stages) {
            const GLuint shader = gl.glCreateShader(st.stage);
            if (shader == 0) {
                deleteShaders();
                return Status::Error(std::string(st.name) + ": glCreateShader(" + StageName(st.stage) + ") failed");
            }
            shaders.push_back(shader);
            const GLchar* text = st.source.data();
            const GLint length = static_cast<GLint>(st.source.size());
            gl.glShaderSource(shader, 1, &text, &length);
            gl.glCompileShader(shader);
            GLint compiled = GL_FALSE;
            gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
            if (compiled != GL_TRUE) {
                std::string log = FormatShaderLog(InfoLog(gl, shader, false), st.name);
                deleteShaders();
                if (log.empty()) {
                    log = std::string(st.name) + ": " + StageName(st.stage) + " shader failed to compile (no log)";
                }
                return Status::Error(log);
            }
        }

        std::string label;
        for (const StageSource& st : stages) {
            label += (label.empty() ? "" : " + ") + std::string(st.name);
        }
        const GLuint linked = gl.glCreateProgram();
        if (linked == 0) {
            deleteShaders();
            return Status::Error(label + ": glCreateProgram failed");
        }
        for (const GLuint shader : shaders) {
            gl.glAttachShader(linked, shader);
        }
        gl.glLinkProgram(linked);
        for (const GLuint shader : shaders) {
            gl.glDetachShader(linked, shader);
        }
        deleteShaders();
        GLint ok = GL_FALSE;
        gl.glGetProgramiv(linked, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE) {
            const std::string log = FormatShaderLog(InfoLog(gl, linked, true), label);
            gl.glDeleteProgram(linked);
            return Status::Error(label + ": link failed" + (log.empty() ? "" : ":\n" + log));
        }
        Destroy();
        program = linked;
        return Status::Ok();
    }

    void OGLShader::Destroy() {
        if (program) {
            gl.glDeleteProgram(program);
            program = 0;
        }
        uniforms.clear();
    }

    GLint OGLShader::Uniform(const char* name) const {
        if (!program) {
            return -1;
        }
        if (const auto it = uniforms.find(name); it != uniforms.end()) {
            return it->second;
        }
        const GLint location = gl.glGetUniformLocation(program, name);
        uniforms.emplace(name, location);
        return location;
    }
}
