#include "DemoMessages.h"

#include <cerrno>
#include <cstdarg>
#include <cstdio>

namespace {
    NCL::CSC8503::ProgressLine* progress = nullptr;
    int stdoutError = 0;
}

void NCL::CSC8503::Say(const char* format, ...) {
    if (progress) progress->Clear();
    va_list args;
    va_start(args, format);
    const int n = std::vprintf(format, args);
    va_end(args);
    if ((n < 0 || std::fflush(stdout) != 0) && stdoutError == 0) {
        stdoutError = errno != 0 ? errno : EIO;
    }
}

void NCL::CSC8503::SayError(const char* format, ...) {
    if (progress) progress->Clear();
    va_list args;
    va_start(args, format);
    std::vfprintf(stderr, format, args);
    va_end(args);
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
