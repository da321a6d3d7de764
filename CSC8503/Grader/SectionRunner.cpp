#include "SectionRunner.h"

#include "CheckContext.h"

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <new>
#include <poll.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <typeinfo>
#include <unistd.h>

namespace NCL::CSC8503::Grader {
    namespace {
        // A child that ran out of memory says so with this exit code after its last line.
        constexpr int ExitAfterMemory = 97;

        using Clock = std::chrono::steady_clock;

        // One field of a protocol line: backslash, tab and newline escaped.
        void AppendField(std::string& line, const std::string& s) {
            line += '\t';
            for (const char c : s) {
                if (c == '\\') line += "\\\\";
                else if (c == '\t') line += "\\t";
                else if (c == '\n') line += "\\n";
                else line += c;
            }
        }
        std::vector<std::string> SplitFields(const std::string& line) {
            std::vector<std::string> out(1);
            for (std::size_t i = 0; i < line.size(); ++i) {
                const char c = line[i];
                if (c == '\t') {
                    out.emplace_back();
                } else if (c == '\\' && i + 1 < line.size()) {
                    const char n = line[++i];
                    out.back() += n == 't' ? '\t' : (n == 'n' ? '\n' : n);
                } else {
                    out.back() += c;
                }
            }
            return out;
        }

        void WriteAll(int fd, const char* data, std::size_t size) {
            while (size > 0) {
                const ssize_t n = ::write(fd, data, size);
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0) return;
                data += n;
                size -= static_cast<std::size_t>(n);
            }
        }
        void WriteLine(int fd, const std::string& line) {
            std::string l = line + "\n";
            WriteAll(fd, l.data(), l.size());
        }

        void SendResult(int fd, std::size_t index, CheckStatus status, double seconds, const std::string& function,
                        const CaseReport& r) {
            std::string line = "R";
            AppendField(line, std::to_string(index));
            AppendField(line, std::to_string(static_cast<int>(status)));
            AppendField(line, std::to_string(seconds));
            AppendField(line, function);
            for (const std::string* f : {&r.name, &r.cast, &r.object, &r.expected, &r.got, &r.note}) {
                AppendField(line, *f);
            }
            WriteLine(fd, line);
        }

        // Where the student's code was when a signal arrived: the innermost frame in namespace
        // NCL::CSC8503::Exercise (the program is linked with -rdynamic so that dladdr names it),
        // sent as a "W" line before the signal is raised again with its default action.
        int whereFd = -1;
        std::size_t whereIndex = 0;

        void OnFatalSignal(int sig) {
            void* frames[64];
            const int n = ::backtrace(frames, 64);
            for (int i = 0; i < n; ++i) {
                Dl_info info;
                if (!::dladdr(frames[i], &info) || !info.dli_sname) continue;
                int ok = -1;
                char* name = abi::__cxa_demangle(info.dli_sname, nullptr, nullptr, &ok);
                const char* text = ok == 0 && name ? name : info.dli_sname;
                static const char prefix[] = "NCL::CSC8503::Exercise::";
                if (std::strncmp(text, prefix, sizeof prefix - 1) == 0) {
                    std::string f(text + sizeof prefix - 1);
                    f = f.substr(0, f.find('('));
                    if (f.rfind("CollisionDetection::", 0) == 0) f = f.substr(20);
                    std::string line = "W";
                    AppendField(line, std::to_string(whereIndex));
                    AppendField(line, f);
                    WriteLine(whereFd, line);
                    break;
                }
            }
            ::signal(sig, SIG_DFL);
            ::raise(sig);
        }

        // Bytes of address space this process maps now (/proc/self/statm's first field); 0 if
        // it cannot be read. Plain reads: it runs in the child between fork and the section.
        rlim_t AddressSpaceInUse() {
            const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
            if (fd < 0) return 0;
            char text[64] = {};
            const ssize_t n = ::read(fd, text, sizeof text - 1);
            ::close(fd);
            if (n <= 0) return 0;
            rlim_t pages = 0;
            for (const char* c = text; *c >= '0' && *c <= '9'; ++c) pages = pages * 10 + static_cast<rlim_t>(*c - '0');
            return pages * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
        }

        void CatchFatalSignals(bool sanitized) {
            static char altStack[1 << 16];
            stack_t ss{};
            ss.ss_sp = altStack;
            ss.ss_size = sizeof altStack;
            ::sigaltstack(&ss, nullptr);
            struct sigaction sa {};
            sa.sa_handler = OnFatalSignal;
            sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
            // Under the sanitizers their own handlers report crashes (with file and line).
            const int crashes[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
            if (!sanitized) {
                for (const int sig : crashes) ::sigaction(sig, &sa, nullptr);
            }
            ::sigaction(SIGXCPU, &sa, nullptr);
            ::sigaction(SIGALRM, &sa, nullptr);
        }

        [[noreturn]] void ChildMain(const SectionDef& s, std::size_t start, int fd, const Limits& limits) {
            whereFd = fd;
            CatchFatalSignals(limits.sanitized);
            for (std::size_t i = start; i < s.checks.size(); ++i) {
                whereIndex = i;
                WriteLine(fd, "S\t" + std::to_string(i));
                CheckContext ctx(fd, static_cast<int>(i));
                const Clock::time_point t0 = Clock::now();
                CheckStatus status = CheckStatus::Passed;
                CaseReport report;
                try {
                    s.checks[i].run(ctx);
                    if (ctx.Failed()) {
                        status = CheckStatus::Failed;
                        report = *ctx.Failure();
                    }
                } catch (const std::bad_alloc&) {
                    // The heap may still be full: write a fixed line without allocating.
                    static char line[512];
                    const int n = std::snprintf(line, sizeof line,
                                                "R\t%zu\t%d\t0\t%s\tallocation failed\t\t\t\tstd::bad_alloc: the memory "
                                                "limit (%zu MiB of address space) was reached\t\n",
                                                i, static_cast<int>(CheckStatus::OutOfMemory), ctx.Function().c_str(),
                                                limits.addressSpaceMiB);
                    WriteAll(fd, line, n > 0 ? static_cast<std::size_t>(n) : 0);
                    ::_exit(ExitAfterMemory);
                } catch (const std::exception& e) {
                    status = CheckStatus::Crashed;
                    report.name = "an exception";
                    report.got = std::string("threw an exception (") + typeid(e).name() + "): " + e.what();
                } catch (...) {
                    status = CheckStatus::Crashed;
                    report.name = "an exception";
                    report.got = "threw an exception that is not a std::exception";
                }
                const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
                SendResult(fd, i, status, secs, ctx.Function(), report);
            }
            ::_exit(0);
        }

        std::string SignalWords(int sig) {
            switch (sig) {
                case SIGSEGV: return "SIGSEGV (segmentation fault: a bad pointer, or a stack overflow)";
                case SIGBUS: return "SIGBUS (bus error: a bad pointer)";
                case SIGFPE: return "SIGFPE (arithmetic error: an integer division by zero)";
                case SIGABRT: return "SIGABRT (abort: a failed assert, std::terminate or a sanitizer)";
                case SIGILL: return "SIGILL (illegal instruction: often a function that returns no value)";
                default: return std::string("signal ") + std::to_string(sig) + " (" + strsignal(sig) + ")";
            }
        }

        std::string ReadFile(const std::string& path, std::size_t maxBytes) {
            std::ifstream in(path, std::ios::binary);
            std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            if (s.size() > maxBytes) s = "...\n" + s.substr(s.size() - maxBytes);
            return s;
        }

        std::string Seconds(double s) {
            char text[32];
            std::snprintf(text, sizeof text, "%g s", s);
            return text;
        }

        void SetLimit(int resource, rlim_t soft, rlim_t hard) {
            const rlimit l{soft, hard};
            ::setrlimit(resource, &l);
        }
    }

    void CheckContext::Calling(const std::string& f) {
        function = f;
        if (fd >= 0) {
            std::string line = "F";
            AppendField(line, std::to_string(index));
            AppendField(line, f);
            WriteLine(fd, line);
        }
    }

    bool CheckContext::Fail(CaseReport report) {
        if (!failure) failure = std::move(report);
        return false;
    }

    SectionResult RunSection(const SectionDef& section, const Limits& limits) {
        SectionResult result;
        result.def = &section;
        for (const CheckDef& c : section.checks) {
            CheckResult r;
            r.id = c.id;
            r.title = c.title;
            result.checks.push_back(r);
        }
        const Clock::time_point sectionStart = Clock::now();
        const Clock::time_point deadline =
            sectionStart + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.wallSeconds));
        std::size_t start = 0;
        int run = 0;
        while (start < section.checks.size()) {
            const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
            if (left <= 0.05) {
                result.stopped = "the section's wall-clock limit (" + Seconds(limits.wallSeconds) + ") was used up";
                break;
            }
            const std::string outPath =
                limits.scratchDir + "/" + section.id + "." + std::to_string(run++) + ".out";
            int fds[2];
            if (::pipe(fds) != 0) {
                result.stopped = std::string("pipe failed: ") + std::strerror(errno);
                break;
            }
            std::fflush(nullptr);
            const pid_t pid = ::fork();
            if (pid < 0) {
                ::close(fds[0]);
                ::close(fds[1]);
                result.stopped = std::string("fork failed: ") + std::strerror(errno);
                break;
            }
            if (pid == 0) {
                ::close(fds[0]);
                const int devnull = ::open("/dev/null", O_RDONLY);
                if (devnull >= 0) ::dup2(devnull, 0);
                const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                if (out >= 0) {
                    ::dup2(out, 1);
                    ::dup2(out, 2);
                }
                const rlim_t cpu = static_cast<rlim_t>(std::max(1.0, std::min(limits.cpuSeconds, left) + 0.999));
                SetLimit(RLIMIT_CPU, cpu, cpu + 1);
                SetLimit(RLIMIT_CORE, 0, 0);
                if (!limits.sanitized) {
                    // On top of what the grader already maps: an ASan build of it reserves
                    // terabytes of shadow at start, which an absolute limit would forbid.
                    const rlim_t bytes = AddressSpaceInUse() + (static_cast<rlim_t>(limits.addressSpaceMiB) << 20);
                    SetLimit(RLIMIT_AS, bytes, bytes);
                }
                itimerval wall{};  // SIGALRM at the section's limit (the parent kills 1 s later)
                wall.it_value.tv_sec = static_cast<time_t>(left);
                wall.it_value.tv_usec = static_cast<suseconds_t>((left - static_cast<double>(wall.it_value.tv_sec)) * 1e6);
                ::setitimer(ITIMER_REAL, &wall, nullptr);
                ChildMain(section, start, fds[1], limits);
            }
            ::close(fds[1]);

            // Read the child's lines until it closes the pipe or the deadline passes.
            std::string buffer;
            std::size_t current = start;  // the check the child is in (last "S")
            bool inCheck = false;
            bool killed = false;
            const Clock::time_point killAt = deadline + std::chrono::seconds(1);  // after the child's own alarm
            for (;;) {
                const double ms = std::chrono::duration<double, std::milli>(killAt - Clock::now()).count();
                if (ms <= 0) {
                    ::kill(pid, SIGKILL);
                    killed = true;
                    break;
                }
                pollfd p{fds[0], POLLIN, 0};
                const int ready = ::poll(&p, 1, static_cast<int>(std::min(ms, 200.0)) + 1);
                if (ready < 0 && errno != EINTR) break;
                if (ready <= 0) continue;
                char chunk[4096];
                const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0) break;
                buffer.append(chunk, static_cast<std::size_t>(n));
                std::size_t nl;
                while ((nl = buffer.find('\n')) != std::string::npos) {
                    const std::vector<std::string> f = SplitFields(buffer.substr(0, nl));
                    buffer.erase(0, nl + 1);
                    if (f.size() < 2) continue;
                    const std::size_t index = std::stoul(f[1]);
                    if (index >= result.checks.size()) continue;
                    CheckResult& r = result.checks[index];
                    if (f[0] == "S") {
                        current = index;
                        inCheck = true;
                    } else if (f[0] == "F" && f.size() >= 3) {
                        r.function = f[2];
                    } else if (f[0] == "W" && f.size() >= 3 && f[2] != r.function) {
                        r.function = f[2] + " (called from " + r.function + ")";
                    } else if (f[0] == "R" && f.size() >= 11) {
                        r.status = static_cast<CheckStatus>(std::stoi(f[2]));
                        r.seconds = std::stod(f[3]);
                        r.function = f[4];
                        r.report = CaseReport{f[5], f[6], f[7], f[8], f[9], f.size() > 10 ? f[10] : ""};
                        inCheck = false;
                        current = index + 1;
                    }
                }
            }
            ::close(fds[0]);
            int status = 0;
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
            const std::string printed = ReadFile(outPath, limits.sanitized ? 1 << 20 : 4096);
            if (!printed.empty()) {
                result.output += printed.size() > 4096 ? printed.substr(printed.size() - 4096) : printed;
            }

            if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !inCheck) {
                break;  // every remaining check reported
            }
            if (WIFEXITED(status) && WEXITSTATUS(status) == ExitAfterMemory) {
                // The check has its result. Code that allocates without bound does it again in the
                // next check: the section stops here, as for a time limit.
                if (current > 0 && current - 1 < result.checks.size()) {
                    result.stopped = result.checks[current - 1].report.got;
                }
                break;
            }
            if (!inCheck) {
                result.stopped = "the section's process ended between checks";
                break;
            }
            CheckResult& r = result.checks[current];
            r.seconds = std::chrono::duration<double>(Clock::now() - sectionStart).count();
            const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
            const std::string in = r.function.empty() ? "" : " in " + r.function;
            if (killed || sig == SIGXCPU || sig == SIGALRM || sig == SIGKILL) {
                r.status = CheckStatus::TimedOut;
                r.report.name = "a time limit";
                const bool cpu = sig == SIGXCPU || (sig == SIGKILL && !killed);
                r.report.got = cpu ? "stopped after " + Seconds(limits.cpuSeconds) + " of CPU time" + in +
                                         " (an infinite loop?)"
                                   : "stopped at the section's wall-clock limit of " + Seconds(limits.wallSeconds) +
                                         in + " (an infinite loop, or waiting for input?)";
                result.stopped = r.report.got;
                break;  // a loop costs the section its limit, once
            }
            r.status = CheckStatus::Crashed;
            r.report.name = "a crash";
            if (sig != 0) {
                r.report.got = "killed by " + SignalWords(sig) + in;
            } else {
                r.report.got = "the process exited with code " + std::to_string(WEXITSTATUS(status)) + in +
                               " (exit() called, or a sanitizer stopped it)";
            }
            // A grader built with ASan: its allocator reports the address-space limit and exits
            // instead of throwing std::bad_alloc.
            if (sig == 0 && (printed.find("AddressSanitizer: out of memory") != std::string::npos ||
                             printed.find("AddressSanitizer failed to allocate") != std::string::npos ||
                             printed.find("ERROR: Failed to mmap") != std::string::npos)) {
                r.status = CheckStatus::OutOfMemory;
                r.report.name = "allocation failed";
                r.report.got = "AddressSanitizer: out of memory: the memory limit (" +
                               std::to_string(limits.addressSpaceMiB) + " MiB of address space) was reached" + in;
                result.stopped = r.report.got;
                break;  // as for std::bad_alloc: the next check would allocate again
            }
            const SanitizerFinding s = FindSanitizerReport(printed, limits.studentDir);
            if (!s.headline.empty()) {
                r.report.got = s.headline + (s.where.empty() ? "" : " at " + s.where) + in;
                r.report.note = "reported by the sanitizers (--sanitize)";
            }
            start = current + 1;  // a crash fails its check only; the next ones run in a new child
        }
        result.seconds = std::chrono::duration<double>(Clock::now() - sectionStart).count();
        return result;
    }

    SanitizerFinding FindSanitizerReport(const std::string& text, const std::string& studentDir) {
        SanitizerFinding f;
        std::istringstream lines(text);
        std::string line;
        std::string dir = studentDir;
        if (!dir.empty() && dir.back() != '/') dir += '/';
        auto relative = [&](const std::string& l) -> std::string {
            const std::size_t at = dir.empty() ? std::string::npos : l.find(dir);
            if (at == std::string::npos) return "";
            std::string rest = l.substr(at + dir.size());
            // file:line[:col] up to the first space or ':' after the line number
            const std::size_t c1 = rest.find(':');
            if (c1 == std::string::npos) return "";
            std::size_t end = c1 + 1;
            while (end < rest.size() && std::isdigit(static_cast<unsigned char>(rest[end]))) ++end;
            return end > c1 + 1 ? rest.substr(0, end) : "";
        };
        while (std::getline(lines, line)) {
            if (f.headline.empty()) {
                const std::size_t asan = line.find("ERROR: AddressSanitizer: ");
                const std::size_t ub = line.find(": runtime error: ");
                const std::size_t lsan = line.find("ERROR: LeakSanitizer: ");
                if (asan != std::string::npos) {
                    std::string h = line.substr(asan + 25);
                    const std::size_t on = h.find(" on ");
                    f.headline = "AddressSanitizer: " + (on == std::string::npos ? h : h.substr(0, on));
                } else if (ub != std::string::npos) {
                    f.headline = "UndefinedBehaviorSanitizer: " + line.substr(ub + 17);
                    f.where = relative(line);
                } else if (lsan != std::string::npos) {
                    f.headline = "LeakSanitizer: " + line.substr(lsan + 22);
                }
                continue;
            }
            if (f.where.empty() && line.find(" #") != std::string::npos) {
                f.where = relative(line);
            }
            if (!f.where.empty()) break;
        }
        return f;
    }
}
