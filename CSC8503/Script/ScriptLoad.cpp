// The script from a file (LoadScript, bounded read) and the diagnostics as text; the parsing
// itself is ScriptParser.cpp.
#include "ScriptParser.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;

std::string ScriptDiagnostic::ToString() const {
    if (line <= 0) {
        return file + ": " + message;
    }
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

std::string ScriptParseResult::ErrorText() const {
    std::string text;
    for (const ScriptDiagnostic& d : errors) {
        text += d.ToString();
        text += '\n';
    }
    return text;
}

ScriptParseResult NCL::CSC8503::LoadScript(const std::string& path, const ScriptParseOptions& options) {
    auto fail = [&](std::string message) {
        ScriptParseResult r;
        r.errors.push_back({path, 0, 0, std::move(message)});
        return r;
    };
    try {
        errno = 0;
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
        if (!file) {
            return fail(std::string("cannot read script: ") + std::strerror(errno != 0 ? errno : ENOENT));
        }
        // Read at most one byte past the limit: a device or pipe that never ends is cut off.
        std::string text;
        char buffer[1 << 16];
        while (text.size() <= ScriptLimits::MaxScriptBytes) {
            const std::size_t got = std::fread(buffer, 1, sizeof(buffer), file.get());
            text.append(buffer, got);
            if (got < sizeof(buffer)) {
                break;
            }
        }
        if (std::ferror(file.get())) {
            return fail(std::string("cannot read script: ") + std::strerror(errno != 0 ? errno : EIO));
        }
        if (text.size() > ScriptLimits::MaxScriptBytes) {
            return fail("the script is larger than " + std::to_string(ScriptLimits::MaxScriptBytes) +
                        " bytes, the most allowed");
        }
        return ParseScript(text, path, options);
    } catch (const std::bad_alloc&) {
        return fail("out of memory while reading the script");
    } catch (const std::exception& e) {
        return fail(std::string("cannot read script: ") + e.what());
    }
}
