#include "OGLShader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <vector>

namespace NCL::Rendering {
    namespace {
        Status ReadText(const std::filesystem::path& path, std::string& out) {
            errno = 0;
            std::ifstream file(path, std::ios::binary);
            if (!file) {
                return Status::Error(path.string() + ": " + std::strerror(errno ? errno : ENOENT));
            }
            out.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
            if (file.bad()) {
                return Status::Error(path.string() + ": read failed: " + std::strerror(errno ? errno : EIO));
            }
            return Status::Ok();
        }

        std::string InfoLog(const GLFunctions& gl, GLuint object, bool isProgram) {
            GLint length = 0;
            (isProgram ? gl.glGetProgramiv : gl.glGetShaderiv)(object, GL_INFO_LOG_LENGTH, &length);
            if (length <= 1) {
                return "";
            }
            std::vector<char> text(static_cast<size_t>(length));
            (isProgram ? gl.glGetProgramInfoLog : gl.glGetShaderInfoLog)(object, length, nullptr, text.data());
            return std::string(text.data());
        }

        // Compiles one stage; returns 0 with `error` set on failure.
        GLuint Compile(const GLFunctions& gl, GLenum stage, std::string_view source, std::string_view name,
                       std::string& error) {
            const GLuint shader = gl.glCreateShader(stage);
            const GLchar* text = source.data();
            const GLint length = static_cast<GLint>(source.size());
            gl.glShaderSource(shader, 1, &text, &length);
            gl.glCompileShader(shader);
            GLint compiled = GL_FALSE;
            gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
            if (!compiled) {
                const std::string log = FormatShaderLog(InfoLog(gl, shader, false), name);
                error = std::string(name) + ": compile failed" + (log.empty() ? "" : ":\n" + log);
                gl.glDeleteShader(shader);
                return 0;
            }
            return shader;
        }
    }

    std::string FormatShaderLog(std::string_view log, std::string_view name) {
        static const std::regex mesa(R"(^\s*\d+:(\d+)\((\d+)\):\s*(.*)$)");
        static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(.*)$)");
        static const std::regex reference(R"(^\s*(ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$)");
        std::string out;
        size_t start = 0;
        while (start < log.size()) {
            size_t end = log.find('\n', start);
            if (end == std::string_view::npos) {
                end = log.size();
            }
            std::string line(log.substr(start, end - start));
            start = end + 1;
            while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\0')) {
                line.pop_back();
            }
            if (line.empty()) {
                continue;
            }
            std::smatch m;
            std::string formatted;
            if (std::regex_match(line, m, mesa)) {
                formatted = std::string(name) + ":" + m[1].str() + ":" + m[2].str() + ": " + m[3].str();
            } else if (std::regex_match(line, m, nvidia)) {
                formatted = std::string(name) + ":" + m[1].str() + ": " + m[2].str();
            } else if (std::regex_match(line, m, reference)) {
                const std::string kind = m[1].str() == "ERROR" ? "error" : "warning";
                formatted = std::string(name) + ":" + m[2].str() + ": " + kind + ": " + m[3].str();
            } else {
                formatted = std::string(name) + ": " + line;
            }
            out += (out.empty() ? "" : "\n") + formatted;
        }
        return out;
    }

    Status OGLShader::Load(const std::filesystem::path& vertexFile, const std::filesystem::path& fragmentFile) {
        std::string vertexSource;
        std::string fragmentSource;
        if (Status read = ReadText(vertexFile, vertexSource); !read) {
            return read;
        }
        if (Status read = ReadText(fragmentFile, fragmentSource); !read) {
            return read;
        }
        return LoadSource(vertexSource, vertexFile.string(), fragmentSource, fragmentFile.string());
    }

    Status OGLShader::LoadSource(std::string_view vertexSource, std::string_view vertexName,
                                 std::string_view fragmentSource, std::string_view fragmentName) {
        std::string error;
        const GLuint vertex = Compile(gl, GL_VERTEX_SHADER, vertexSource, vertexName, error);
        if (!vertex) {
            return Status::Error(error);
        }
        const GLuint fragment = Compile(gl, GL_FRAGMENT_SHADER, fragmentSource, fragmentName, error);
        if (!fragment) {
            gl.glDeleteShader(vertex);
            return Status::Error(error);
        }
        const GLuint linked = gl.glCreateProgram();
        gl.glAttachShader(linked, vertex);
        gl.glAttachShader(linked, fragment);
        gl.glLinkProgram(linked);
        gl.glDetachShader(linked, vertex);
        gl.glDetachShader(linked, fragment);
        gl.glDeleteShader(vertex);
        gl.glDeleteShader(fragment);
        GLint ok = GL_FALSE;
        gl.glGetProgramiv(linked, GL_LINK_STATUS, &ok);
        if (!ok) {
            const std::string label = std::string(vertexName) + " + " + std::string(fragmentName);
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
    }
}
