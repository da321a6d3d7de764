#pragma once
// Reads a whole demo script and checks all of it before anything runs, so a typo on line 90
// fails at once rather than after 89 lines of rendering. The language is ScriptCommand.h.
#include "ScriptCommand.h"

#include <string>
#include <string_view>
#include <vector>

namespace NCL::CSC8503 {
    struct ScriptDiagnostic {
        std::string file;     // the name given to the parser, as given
        int line = 0;         // 1-based; 0 for a problem with the file as a whole
        int column = 0;       // 1-based byte column; 0 with line 0
        std::string message;

        // "file:line:column: message", or "file: message" when line is 0.
        std::string ToString() const;
    };

    // A script that parsed cleanly, ready for ScriptRunner.
    struct Script {
        std::string fileName;
        int windowWidth = 0;          // from `window`, else ScriptParseOptions' default
        int windowHeight = 0;
        bool windowFromScript = false;
        std::vector<ScriptCommand> commands;   // in script order, at least one
        std::string source;           // the text parsed (a byte-order mark removed), for reports
    };

    struct ScriptParseOptions {
        // The window size when the script has no `window` line (the demo's --size). Mouse and
        // click positions are checked against whichever size is in effect.
        int defaultWindowWidth = 1280;
        int defaultWindowHeight = 720;
    };

    struct ScriptParseResult {
        Script script;                          // meaningful only when Ok()
        std::vector<ScriptDiagnostic> errors;   // in file order

        bool Ok() const { return errors.empty(); }
        // Every error's ToString(), one per line, each ending in '\n'.
        std::string ErrorText() const;
    };

    // Parses script text; fileName is used only in messages and Script::fileName. Never asserts
    // or throws; reports up to ScriptLimits::MaxErrors problems, each "file:line:column: message"
    // ("file: message" for the file as a whole), and stops at once on a NUL byte (a binary
    // file), a file over MaxScriptBytes or too many commands. A script with no commands is an
    // error; a UTF-8 byte-order mark is skipped; lines end in "\n" or "\r\n"; a control
    // character other than tab is an error; a line over MaxLineBytes is rejected untokenised.
    ScriptParseResult ParseScript(std::string_view text, std::string_view fileName,
                                  const ScriptParseOptions& options = {});

    // Reads and parses the file at `path`. A file that cannot be opened or read gives one error
    // naming the path and the system's reason:
    //     missing.txt: cannot read script: No such file or directory
    ScriptParseResult LoadScript(const std::string& path, const ScriptParseOptions& options = {});
}
