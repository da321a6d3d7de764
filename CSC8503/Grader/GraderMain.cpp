// csc8503-grade: grades the student folder it was built against (tools/grade.sh builds it).
//   csc8503-grade [--out DIR] [--section ID]... [--list] [--verbose] [--cpu S] [--wall S]
//                 [--memory MIB] [--student-demo EXE --reference-demo EXE --script FILE --scene FILE]
// Prints the grade, writes grade.txt, grade.json, grade.xml (JUnit) and grade.html into --out,
// and exits with GradeExit (0 every required section passed, 1 not, 2 bad usage, 5 an output
// could not be written).
#include "DemoPictures.h"
#include "GradePage.h"
#include "GradeReport.h"
#include "Sections.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <unistd.h>

// The folder this grader was built against and whether its code is instrumented: defined in the
// source ncl_add_grader writes for each grader executable.
extern const char* const NCLGraderStudentDir;
extern const bool NCLGraderSanitized;

using namespace NCL::CSC8503::Grader;
namespace fs = std::filesystem;

namespace {
    // Writes `text` to `path` through a temporary file and a rename: never half a file.
    bool WriteFile(const fs::path& path, const std::string& text) {
        const fs::path tmp = path.string() + ".tmp";
        {
            std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
            out << text;
            if (!out.flush()) return false;
        }
        std::error_code ec;
        fs::rename(tmp, path, ec);
        return !ec;
    }
}

int main(int argc, char** argv) {
    CLI::App app{"Grades a Raycasting tutorial student folder, section by section."};
    std::string out = "grade";
    std::vector<std::string> only;
    bool list = false, verbose = false;
    Limits limits;
    limits.studentDir = NCLGraderStudentDir;
    limits.sanitized = NCLGraderSanitized;
    PictureRun pictures;
    app.add_option("--out", out, "folder for grade.txt, grade.json, grade.xml, grade.html");
    app.add_option("--section", only, "grade only these sections (ids as --list prints them)");
    app.add_flag("--list", list, "list the sections and their checks, and exit");
    app.add_flag("--verbose", verbose, "print every failing check in full, not only each section's first");
    app.add_option("--cpu", limits.cpuSeconds, "CPU seconds per section")->check(CLI::Range(0.1, 600.0));
    app.add_option("--wall", limits.wallSeconds, "wall-clock seconds per section")->check(CLI::Range(0.1, 600.0));
    app.add_option("--memory", limits.addressSpaceMiB, "MiB of address space per section")->check(CLI::Range(64, 1 << 20));
    app.add_option("--student-demo", pictures.studentDemo, "the demo built on the student's folder (pictures)");
    app.add_option("--reference-demo", pictures.referenceDemo, "the reference demo (pictures)");
    app.add_option("--script", pictures.script, "the clicks both demos run (pictures)");
    app.add_option("--scene", pictures.sceneFile, "the scene both demos load (its camera marks the hits)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : static_cast<int>(GradeExit::BadUsage);
    }

    std::vector<SectionDef> all = AllSections();
    if (list) {
        for (const SectionDef& s : all) {
            std::printf("%s  (%s; %s)  %s\n", s.id.c_str(), SectionKindName(s.kind), s.functions.c_str(), s.title.c_str());
            for (const CheckDef& c : s.checks) std::printf("    %s/%s  %s\n", s.id.c_str(), c.id.c_str(), c.title.c_str());
        }
        return 0;
    }
    std::vector<SectionDef> chosen;
    for (SectionDef& s : all) {
        if (only.empty() || std::find(only.begin(), only.end(), s.id) != only.end()) chosen.push_back(std::move(s));
    }
    for (const std::string& id : only) {
        if (std::none_of(chosen.begin(), chosen.end(), [&](const SectionDef& s) { return s.id == id; })) {
            std::fprintf(stderr, "csc8503-grade: no section '%s' (--list shows them)\n", CleanText(id).c_str());
            return static_cast<int>(GradeExit::BadUsage);
        }
    }

    std::error_code ec;
    fs::create_directories(fs::path(out) / "sections", ec);
    if (ec) {
        std::fprintf(stderr, "csc8503-grade: cannot make %s: %s\n", out.c_str(), ec.message().c_str());
        return static_cast<int>(GradeExit::OutputFailed);
    }
    limits.scratchDir = (fs::path(out) / "sections").string();

    const auto t0 = std::chrono::steady_clock::now();
    Grade g;
    g.studentDir = limits.studentDir;
    g.limits = limits;
    for (const SectionDef& s : chosen) {
        g.sections.push_back(RunSection(s, limits));
    }
    g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::optional<Pictures> pics;
    if (!pictures.studentDemo.empty() && !pictures.referenceDemo.empty() && !pictures.script.empty()) {
        pictures.outDir = out;
        pics = MakePictures(pictures);
    }

    char host[256] = "";
    ::gethostname(host, sizeof host - 1);
    const std::string text = GradeText(g, verbose);
    std::fputs(text.c_str(), stdout);
    const fs::path dir(out);
    const bool written = WriteFile(dir / "grade.txt", GradeText(g, true)) && WriteFile(dir / "grade.json", GradeJson(g)) &&
                         WriteFile(dir / "grade.xml", GradeJUnit(g, host)) &&
                         WriteFile(dir / "grade.html", GradePageHtml(g, pics ? &*pics : nullptr));
    if (!written) {
        std::fprintf(stderr, "csc8503-grade: could not write the grade files in %s\n", out.c_str());
        return static_cast<int>(GradeExit::OutputFailed);
    }
    std::printf("wrote %s/grade.html, grade.json, grade.xml (JUnit), grade.txt\n", out.c_str());
    return static_cast<int>(g.Exit());
}
