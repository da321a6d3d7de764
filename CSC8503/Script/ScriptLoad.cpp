// The script from a file (LoadScript, through ReadInputFile) and the diagnostics as text; the parsing
// itself is ScriptParser.cpp.
#include "ScriptParser.h"

#include "InputFile.h"

#include <exception>
#include <new>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;

static_assert(ScriptLimits::MaxScriptBytes == Rendering::ScriptInput.maxBytes);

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
        std::string text;
        if (const Rendering::Status read = Rendering::ReadInputFile(path, Rendering::ScriptInput, text); !read) {
            // The reader's message starts "<path>: "; the diagnostic adds the path itself.
            const std::string& message = read.Message();
            return fail(message.starts_with(path + ": ") ? message.substr(path.size() + 2) : message);
        }
        return ParseScript(text, path, options);
    } catch (const std::bad_alloc&) {
        return fail("out of memory while reading the script");
    } catch (const std::exception& e) {
        return fail(std::string("cannot read script: ") + e.what());
    }
}
