#pragma once
// Reads a whole demo script and checks all of it before anything runs, so a typo on line 90
// fails at once rather than after 89 lines of rendering. The language and its frame rules are
// described in ScriptRunner.h; this file states what the parser accepts and how it reports.
//
// Reporting: every problem is a ScriptDiagnostic, printed as
//     demo.txt:12:7: unknown command 'clik' (did you mean 'click'?)
// (file, 1-based line, 1-based byte column of the offending token, message); problems with the
// file as a whole have no line ("demo.txt: the script has no commands"). The parser never
// asserts, throws or stops at the first error of a line-by-line kind: it reports up to
// ScriptLimits::MaxErrors of them. It stops at once on a NUL byte (a binary file), a file over
// ScriptLimits::MaxScriptBytes, or too many commands.
//
// Whole-file rules:
//  - An empty script, or one with only comments and blank lines, is an error
//    ("the script has no commands"): running nothing is never what was meant.
//  - A UTF-8 byte-order mark at the start is skipped. Lines end in "\n" or "\r\n".
//  - Any NUL byte is an error at its line and column ("NUL byte; this looks like a binary
//    file, not a script"); so is any other control character but tab (a lone '\r' included).
//  - A line longer than ScriptLimits::MaxLineBytes is rejected without being tokenised, so a
//    10 MB line costs one memchr.
// Per-command rules are listed with each command in ScriptRunner.h.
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

    // Parses script text; fileName is used only in messages and Script::fileName.
    ScriptParseResult ParseScript(std::string_view text, std::string_view fileName,
                                  const ScriptParseOptions& options = {});

    // Reads and parses the file at `path`. A file that cannot be opened or read gives one error
    // naming the path and the system's reason:
    //     missing.txt: cannot read script: No such file or directory
    ScriptParseResult LoadScript(const std::string& path, const ScriptParseOptions& options = {});
}
