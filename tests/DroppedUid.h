#pragma once
// Permission checks that also run as root. Mode bits do not stop root, so as root the operation
// runs in a forked child that has dropped to uid and gid 65534 (nobody, as the shell robustness
// cases do with setpriv); otherwise it runs in this process, as the user running the tests.
//   DroppedUid::Scratch dir;                   a folder under /tmp owned by whoever runs the body
//   DroppedUid::Outcome r = DroppedUid::RunUnprivileged([&] { return SomeCall(dir.path).Message(); });
//   ASSERT_TRUE(r.ran) << r.error;  EXPECT_EQ(r.output, "...");
// The body must not use GoogleTest assertions (a child's failures would be lost): it returns the
// text to check, which the child sends back through a pipe. The folder is under /tmp, not the
// build tree, so the check works wherever the checkout lives (a mode-700 /root clone included).
#include <grp.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

namespace DroppedUid {
    inline constexpr uid_t kNobody = 65534;

    inline bool IsRoot() { return ::geteuid() == 0; }

    // A fresh folder /tmp/ncl-unprivileged-XXXXXX, mode 0755, owned by the user that
    // RunUnprivileged runs its body as (nobody when this process is root); removed afterwards.
    class Scratch {
    public:
        Scratch() {
            char name[] = "/tmp/ncl-unprivileged-XXXXXX";
            if (!::mkdtemp(name)) {
                error = std::string("mkdtemp /tmp/ncl-unprivileged-XXXXXX: ") + std::strerror(errno);
                return;
            }
            path = name;
            if (::chmod(name, 0755) != 0) {
                error = path.string() + ": chmod: " + std::strerror(errno);
            } else if (IsRoot() && ::chown(name, kNobody, kNobody) != 0) {
                error = path.string() + ": chown to 65534: " + std::strerror(errno);
            }
        }
        ~Scratch() {
            if (!path.empty()) {
                std::error_code ignored;
                std::filesystem::permissions(path, std::filesystem::perms::owner_all,
                                             std::filesystem::perm_options::add, ignored);
                std::filesystem::remove_all(path, ignored);
            }
        }
        Scratch(const Scratch&) = delete;
        Scratch& operator=(const Scratch&) = delete;

        bool Ok() const { return error.empty(); }

        std::filesystem::path path;
        std::string error;  // empty when the folder is ready
    };

    struct Outcome {
        bool ran = false;     // the body ran (under uid 65534 when this process is root)
        std::string output;   // what the body returned
        std::string error;    // why it did not run: fork, pipe, dropping the uid, the child dying
    };

    // Runs `body` (returning std::string) as an unprivileged user: in a child under uid/gid 65534
    // with no supplementary groups when this process is root, here otherwise. The child checks that
    // the drop took (euid 65534, and setuid(0) refused) before running the body.
    template <typename Body>
    Outcome RunUnprivileged(Body&& body) {
        Outcome result;
        if (!IsRoot()) {
            result.output = body();
            result.ran = true;
            return result;
        }
        int fds[2];
        if (::pipe(fds) != 0) {
            result.error = std::string("pipe: ") + std::strerror(errno);
            return result;
        }
        const pid_t pid = ::fork();
        if (pid < 0) {
            result.error = std::string("fork: ") + std::strerror(errno);
            ::close(fds[0]);
            ::close(fds[1]);
            return result;
        }
        if (pid == 0) {  // child: report through the pipe and the exit code, never return
            ::close(fds[0]);
            auto send = [&](const std::string& text, int code) {
                std::size_t at = 0;
                while (at < text.size()) {
                    const ssize_t n = ::write(fds[1], text.data() + at, text.size() - at);
                    if (n <= 0) break;
                    at += static_cast<std::size_t>(n);
                }
                ::_exit(code);  // no atexit handlers: the parent owns the test's state
            };
            if (::setgroups(0, nullptr) != 0) send(std::string("setgroups: ") + std::strerror(errno), 101);
            if (::setgid(kNobody) != 0) send(std::string("setgid(65534): ") + std::strerror(errno), 102);
            if (::setuid(kNobody) != 0) send(std::string("setuid(65534): ") + std::strerror(errno), 103);
            if (::geteuid() != kNobody || ::setuid(0) == 0) send("the uid did not drop to 65534", 104);
            send(body(), 0);
        }
        ::close(fds[1]);
        std::string text;
        char buffer[4096];
        for (;;) {
            const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
            if (n > 0) {
                text.append(buffer, static_cast<std::size_t>(n));
            } else if (n == 0 || errno != EINTR) {
                break;
            }
        }
        ::close(fds[0]);
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
            result.ran = true;
            result.output = text;
        } else if (WIFEXITED(status)) {
            result.error = "the child under uid 65534 exited with " + std::to_string(WEXITSTATUS(status)) + ": " + text;
        } else {
            result.error = "the child under uid 65534 died of signal " +
                           std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        }
        return result;
    }
}
