#pragma once
// The demo's lines to the user. stdout reports instead of killing: SIGPIPE is ignored, so a
// closed reader or a full device shows up as an errno, remembered once; the run goes on and ends
// with exit 4 (RunDemo). Every line first clears the progress line, if one is shown.
#include "ExitCode.h"
#include "ProgressLine.h"
#include "ScriptParser.h"

#include <string>

namespace NCL::CSC8503 {
    // printf to stdout, remembering the first failure. Both Say and SayError show control
    // characters and malformed UTF-8 as escapes (TerminalText): names reach a terminal as text.
    void Say(const char* format, ...) __attribute__((format(printf, 1, 2)));
    // printf to stderr.
    void SayError(const char* format, ...) __attribute__((format(printf, 1, 2)));
    // The message on stderr; returns `code`.
    ExitCode Fail(ExitCode code, const std::string& message);
    // "script.txt:LINE:COLUMN".
    std::string Place(const Script& script, const CommandPlace& at);

    // The progress line to clear before each line (null: none).
    void SetProgressLine(ProgressLine* line);
    // Forgets earlier stdout failures; `error` is the errno to start with (0 none).
    void ResetStdoutError(int error);
    // The first stdout failure's errno, 0 when none.
    int StdoutError();
}
