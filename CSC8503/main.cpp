// The demo: runs TutorialGame on a script of input, headless, and writes what it sees.
//   csc8503-demo [SCRIPT] [--out DIR] [--gl auto|egl-device|egl-surfaceless|osmesa] [--size WxH]
//                [--dump-scene FILE] [--assets DIR] [--msaa 1|4] [--no-shader-cache]
//                [--scene FILE.json] [--update-goldens] [--report] [--junit NAME.xml]
//                [--video NAME.mp4|.webm|.gif] [--video-fps N] [--video-encoder NAME]
// Per screenshot it prints the file written; at the end a summary line (and, with --report,
// the report's path). Exit codes: DemoOptions.h.
#include "DemoMessages.h"
#include "DemoOptions.h"
#include "DemoRun.h"

#include <fcntl.h>
#include <unistd.h>

#include <exception>
#include <filesystem>

int main(int argc, char** argv) {
    // A closed stdin, stdout or stderr would hand its number to the first output file opened, and
    // the run's messages would land in a PNG: hold each with /dev/null, and report a closed stdout.
    bool stdoutClosed = false;
    for (int fd = 0; fd <= 2; ++fd) {
        if (::fcntl(fd, F_GETFD) < 0) {
            stdoutClosed = stdoutClosed || fd == 1;
            const int null = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
            if (null >= 0 && null != fd) {
                ::dup2(null, fd);
                ::close(null);
            }
        }
    }
    NCL::CSC8503::InstallDemoSignalHandlers();
    NCL::CSC8503::DemoOptions options;
    if (const auto code = NCL::CSC8503::ParseDemoOptions(argc, argv, options)) {
        return NCL::CSC8503::ExitStatus(*code);
    }
    options.stdoutClosed = stdoutClosed;
    // Every read and write reports a status; an exception that still escapes is an I/O failure
    // named with its path (exit 4), never an abort that leaves the lock file behind.
    try {
        return NCL::CSC8503::ExitStatus(NCL::CSC8503::RunDemo(options));
    } catch (const std::filesystem::filesystem_error& e) {
        NCL::CSC8503::SayError("csc8503-demo: %s\n", e.what());
    } catch (const std::exception& e) {
        NCL::CSC8503::SayError("csc8503-demo: unexpected failure: %s\n", e.what());
    }
    return NCL::CSC8503::ExitStatus(NCL::CSC8503::ExitCode::IOFailure);
}
