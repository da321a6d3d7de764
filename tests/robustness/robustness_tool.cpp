// Helper for the robustness tests (demo_cases.sh), so they need nothing but bash:
//   robustness-tool check-outputs DIR   every *.png under DIR decodes, every line of every
//                                        events.jsonl parses as a JSON object and ends in '\n';
//                                        prints "pngs N, events N, temporaries N" (temporaries:
//                                        OutputFolder's .ncl-*.tmp and the older .NAME.tmp.*); exit 1 if not.
//   robustness-tool maxrss CMD ARGS...  runs CMD, prints "maxrss KIB" (the child's peak resident
//                                        set, getrusage) on stderr, exits with CMD's status.
#include "ImageReader.h"
#include "OutputFolder.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {
    int CheckOutputs(const fs::path& dir) {
        int pngs = 0, events = 0, temporaries = 0, bad = 0;
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
            const std::string name = e.path().filename().string();
            if (NCL::Rendering::IsTemporaryName(name) || (name.starts_with(".") && name.find(".tmp.") != std::string::npos)) {
                ++temporaries;   // an atomic write in flight when the process died (any file type)
                continue;
            }
            if (!e.is_regular_file()) {
                continue;
            }
            if (false) {
                ++temporaries;   // an atomic write in flight when the process died
            } else if (e.path().extension() == ".png") {
                NCL::Rendering::Image image;
                if (const NCL::Rendering::Status s = NCL::Rendering::ReadImage(e.path(), image); !s) {
                    std::fprintf(stderr, "broken PNG: %s\n", s.Message().c_str());
                    ++bad;
                }
                ++pngs;
            } else if (name == "events.jsonl") {
                std::ifstream in(e.path(), std::ios::binary);
                const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
                if (!text.empty() && text.back() != '\n') {
                    std::fprintf(stderr, "%s: last line is not complete\n", e.path().c_str());
                    ++bad;
                }
                std::size_t start = 0;
                while (start < text.size()) {
                    std::size_t end = text.find('\n', start);
                    if (end == std::string::npos) {
                        end = text.size();
                    }
                    const nlohmann::json j = nlohmann::json::parse(text.substr(start, end - start), nullptr, false);
                    if (j.is_discarded() || !j.is_object()) {
                        std::fprintf(stderr, "%s: line %d does not parse\n", e.path().c_str(), events + 1);
                        ++bad;
                    }
                    ++events;
                    start = end + 1;
                }
            }
        }
        std::printf("pngs %d, events %d, temporaries %d\n", pngs, events, temporaries);
        return bad == 0 ? 0 : 1;
    }

    int MaxRss(char** argv) {
        const pid_t pid = ::fork();
        if (pid < 0) {
            std::perror("fork");
            return 125;
        }
        if (pid == 0) {
            ::execvp(argv[0], argv);
            std::perror(argv[0]);
            ::_exit(127);
        }
        int status = 0;
        rusage usage{};
        if (::wait4(pid, &status, 0, &usage) < 0) {
            std::perror("wait4");
            return 125;
        }
        std::fprintf(stderr, "maxrss %ld\n", usage.ru_maxrss);
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
}

int main(int argc, char** argv) {
    if (argc >= 3 && std::strcmp(argv[1], "check-outputs") == 0) {
        return CheckOutputs(argv[2]);
    }
    if (argc >= 3 && std::strcmp(argv[1], "maxrss") == 0) {
        return MaxRss(argv + 2);
    }
    std::fprintf(stderr, "usage: %s check-outputs DIR | maxrss CMD [ARGS...]\n", argv[0]);
    return 2;
}
