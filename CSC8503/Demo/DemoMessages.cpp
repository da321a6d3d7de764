#include "DemoMessages.h"

#include "TextEscape.h"

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <string>

namespace {
    NCL::CSC8503::ProgressLine* progress = nullptr;
    int stdoutError = 0;

    // The formatted line with control characters and malformed UTF-8 shown as escapes.
    std::string TerminalLine(const char* format, va_list args) {
        va_list copy;
        va_copy(copy, args);
        const int n = std::vsnprintf(nullptr, 0, format, copy);
        va_end(copy);
        if (n <= 0) return {};
        std::string text(static_cast<std::size_t>(n) + 1, '\0');
        std::vsnprintf(text.data(), text.size(), format, args);
        text.resize(static_cast<std::size_t>(n));
        return NCL::CSC8503::TerminalText(text);
    }
}

void NCL::CSC8503::Say(const char* format, ...) {
    if (progress) progress->Clear();
    va_list args;
    va_start(args, format);
    const std::string line = TerminalLine(format, args);
    va_end(args);
    const bool written = std::fwrite(line.data(), 1, line.size(), stdout) == line.size();
    if ((!written || std::fflush(stdout) != 0) && stdoutError == 0) {
        stdoutError = errno != 0 ? errno : EIO;
    }
}

void NCL::CSC8503::SayError(const char* format, ...) {
    if (progress) progress->Clear();
    va_list args;
    va_start(args, format);
    const std::string line = TerminalLine(format, args);
    va_end(args);
    std::fwrite(line.data(), 1, line.size(), stderr);
}

NCL::CSC8503::ExitCode NCL::CSC8503::Fail(ExitCode code, const std::string& message) {
    SayError("%s\n", message.c_str());
    return code;
}

std::string NCL::CSC8503::Place(const Script& script, const CommandPlace& at) {
    return script.fileName + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

void NCL::CSC8503::SetProgressLine(ProgressLine* line) { progress = line; }
void NCL::CSC8503::ResetStdoutError(int error) { stdoutError = error; }
int NCL::CSC8503::StdoutError() { return stdoutError; }
