// RunDemo (DemoRun.h): a DemoSession started, played and stopped; the signals that stop it.
#include "DemoRun.h"

#include "DemoSession.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

using namespace NCL::CSC8503;

namespace {
    volatile std::sig_atomic_t stopSignal = 0;

    void OnStopSignal(int sig) { stopSignal = sig; }
}

int NCL::CSC8503::PendingStopSignal() { return stopSignal; }

std::optional<ExitCode> NCL::CSC8503::StoppedBeforeFirstFrame() {
    const int sig = stopSignal;
    if (sig == 0) {
        return std::nullopt;
    }
    SayError("stopped by SIG%s before the first frame; nothing was written\n", sig == SIGINT ? "INT" : "TERM");
    return sig == SIGINT ? ExitCode::Interrupted : ExitCode::Terminated;
}

ExitCode NCL::CSC8503::RunDemo(const DemoOptions& options) {
    std::fflush(stdout);
    std::clearerr(stdout);
    ResetStdoutError(options.stdoutClosed ? EBADF : 0);
    ExitCode code = ExitCode::Success;
    {
        DemoSession session(options);
        if (const auto failed = session.Start()) {
            code = *failed;
            session.Abandon();
        } else {
            code = session.Play();
        }
    }
    if (const int stdoutError = StdoutError(); stdoutError != 0) {
        std::fprintf(stderr, "stdout: cannot write: %s%s\n", std::strerror(stdoutError),
                     options.stdoutClosed ? " (stdout was closed when the run started)"
                                          : "; the run went on and every output was still written");
        if (code == ExitCode::Success || code == ExitCode::ExpectFailed) {
            code = ExitCode::IOFailure;
        }
    }
    return code;
}

void NCL::CSC8503::InstallDemoSignalHandlers() {
    struct sigaction stop {};
    stop.sa_handler = OnStopSignal;
    sigemptyset(&stop.sa_mask);
    // SA_RESTART: the libraries below (Mesa, FFmpeg, stdio) are not all written for EINTR. Nothing
    // the run reads can block (ReadInputFile opens O_NONBLOCK, regular files only), and the flag
    // is looked at between the setup's steps (StoppedBeforeFirstFrame) and before every frame.
    stop.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &stop, nullptr);
    ::sigaction(SIGTERM, &stop, nullptr);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    ::sigaction(SIGPIPE, &ignore, nullptr);
    ::sigaction(SIGXFSZ, &ignore, nullptr);
}
