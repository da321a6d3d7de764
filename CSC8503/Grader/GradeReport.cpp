#include "GradeReport.h"

#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <cstdio>
#include <sstream>

namespace NCL::CSC8503::Grader {
    const char* SectionKindName(SectionKind k) {
        switch (k) {
            case SectionKind::Required: return "required";
            case SectionKind::Theory: return "theory";
            case SectionKind::FurtherWork: return "further work";
            case SectionKind::Beyond: return "beyond the tutorial";
        }
        return "?";
    }

    const char* CheckStatusName(CheckStatus s) {
        switch (s) {
            case CheckStatus::Passed: return "passed";
            case CheckStatus::Failed: return "failed";
            case CheckStatus::Crashed: return "crashed";
            case CheckStatus::TimedOut: return "timed out";
            case CheckStatus::OutOfMemory: return "out of memory";
            case CheckStatus::NotRun: return "not run";
        }
        return "?";
    }

    int SectionResult::Passed() const {
        int n = 0;
        for (const CheckResult& c : checks) n += c.status == CheckStatus::Passed;
        return n;
    }

    bool Grade::RequiredPassed() const {
        for (const SectionResult& s : sections) {
            if (s.def->kind == SectionKind::Required && !s.AllPassed()) return false;
        }
        return true;
    }

    std::string CleanText(const std::string& s) {
        std::string out;
        out.reserve(s.size());
        for (std::size_t i = 0; i < s.size();) {
            const unsigned char c = static_cast<unsigned char>(s[i]);
            if (c < 0x80) {
                out += (c < 0x20 && c != '\t' && c != '\n') || c == 0x7f ? '?' : static_cast<char>(c);
                ++i;
                continue;
            }
            // A well-formed UTF-8 sequence of 2 to 4 bytes is kept whole.
            const int len = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
            bool ok = len > 0 && i + len <= s.size() && c >= 0xC2 && c <= 0xF4;
            for (int k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
            if (ok) {
                out.append(s, i, len);
                i += len;
            } else {
                out += '?';
                ++i;
            }
        }
        return out;
    }

    namespace {
        std::string Indent(const std::string& text, const std::string& pad) {
            std::string out;
            std::istringstream in(text);
            std::string line;
            bool first = true;
            while (std::getline(in, line)) {
                if (!first) out += "\n" + pad;
                out += line;
                first = false;
            }
            return out;
        }

        void CaseLines(std::string& t, const CheckResult& c, const std::string& pad) {
            const CaseReport& r = c.report;
            auto row = [&](const char* label, const std::string& v) {
                if (!v.empty()) t += pad + label + Indent(CleanText(v), pad + "          ") + "\n";
            };
            row("case:     ", r.name);
            row("cast:     ", r.cast);
            row("at:       ", r.object);
            row("expected: ", r.expected);
            row("got:      ", r.got);
            if (!c.function.empty() && c.status != CheckStatus::Failed) row("in:       ", c.function);
            row("note:     ", r.note);
        }

        std::string Fraction(const SectionResult& s) {
            return std::to_string(s.Passed()) + "/" + std::to_string(s.checks.size());
        }

        std::string OneLine(const CheckResult& c) {
            if (c.report.got.empty()) return CheckStatusName(c.status);
            std::string m = c.report.expected.empty() ? "" : "expected " + c.report.expected + "; ";
            m += "got " + c.report.got;
            for (char& ch : m) {
                if (ch == '\n') ch = ' ';
            }
            return CleanText(m);
        }
    }

    std::string GradeText(const Grade& g, bool verbose) {
        std::string t;
        char limits[160];
        std::snprintf(limits, sizeof limits,
                      "each section in its own process: %g s CPU, %g s wall clock, %s",
                      g.limits.cpuSeconds, g.limits.wallSeconds,
                      g.limits.sanitized ? "ASan + UBSan" : (std::to_string(g.limits.addressSpaceMiB) + " MiB").c_str());
        t += "Grading " + CleanText(g.studentDir) + "\n(" + limits + ")\n";
        SectionKind kind = SectionKind::Required;
        bool firstGroup = true;
        for (const SectionResult& s : g.sections) {
            if (firstGroup || s.def->kind != kind) {
                kind = s.def->kind;
                firstGroup = false;
                t += std::string("\n") + SectionKindName(kind) +
                     (kind == SectionKind::Required ? "" : " (optional, graded apart)") + "\n";
            }
            t += std::string(s.AllPassed() ? "  :) " : "  :( ") + s.def->title + "  " + Fraction(s) +
                 "   [" + s.def->id + ": " + s.def->functions + "]\n";
            bool shown = false;
            for (const CheckResult& c : s.checks) {
                if (c.status == CheckStatus::Passed) continue;
                if (!shown || verbose) {
                    t += std::string("     :( ") + c.title + "  (" + CheckStatusName(c.status) + ")\n";
                    CaseLines(t, c, "        ");
                    shown = true;
                } else {
                    t += std::string("     :( ") + c.title + "  (" + CheckStatusName(c.status) + ")\n";
                }
            }
            if (!s.stopped.empty() && !shown) t += "     stopped: " + CleanText(s.stopped) + "\n";
        }
        int req = 0, reqPassed = 0;
        for (const SectionResult& s : g.sections) {
            if (s.def->kind != SectionKind::Required) continue;
            ++req;
            reqPassed += s.AllPassed();
        }
        char tail[160];
        std::snprintf(tail, sizeof tail, "\nrequired sections: %d of %d pass (%.2f s); exit %d\n", reqPassed, req,
                      g.seconds, static_cast<int>(g.Exit()));
        t += tail;
        return t;
    }

    std::string GradeJUnit(const Grade& g, const std::string& hostname) {
        pugi::xml_document doc;
        pugi::xml_node decl = doc.append_child(pugi::node_declaration);
        decl.append_attribute("version") = "1.0";
        decl.append_attribute("encoding") = "UTF-8";
        pugi::xml_node root = doc.append_child("testsuites");
        root.append_attribute("name") = ("grade " + CleanText(g.studentDir)).c_str();
        int tests = 0, failures = 0, errors = 0;
        for (const SectionResult& s : g.sections) {
            pugi::xml_node suite = root.append_child("testsuite");
            suite.append_attribute("name") = (s.def->id + ": " + s.def->title).c_str();
            int sf = 0, se = 0, ss = 0;
            for (const CheckResult& c : s.checks) {
                sf += c.status == CheckStatus::Failed;
                se += c.status == CheckStatus::Crashed || c.status == CheckStatus::TimedOut ||
                      c.status == CheckStatus::OutOfMemory;
                ss += c.status == CheckStatus::NotRun;
            }
            suite.append_attribute("tests") = std::to_string(s.checks.size()).c_str();
            suite.append_attribute("failures") = std::to_string(sf).c_str();
            suite.append_attribute("errors") = std::to_string(se).c_str();
            suite.append_attribute("skipped") = std::to_string(ss).c_str();
            suite.append_attribute("time") = std::to_string(s.seconds).c_str();
            if (!hostname.empty()) suite.append_attribute("hostname") = CleanText(hostname).c_str();
            pugi::xml_node props = suite.append_child("properties");
            auto prop = [&](const char* name, const std::string& value) {
                pugi::xml_node p = props.append_child("property");
                p.append_attribute("name") = name;
                p.append_attribute("value") = CleanText(value).c_str();
            };
            prop("kind", SectionKindName(s.def->kind));
            prop("functions", s.def->functions);
            tests += static_cast<int>(s.checks.size());
            failures += sf;
            errors += se;
            for (const CheckResult& c : s.checks) {
                pugi::xml_node tc = suite.append_child("testcase");
                tc.append_attribute("name") = (c.id + ": " + c.title).c_str();
                tc.append_attribute("classname") = ("grade." + s.def->id).c_str();
                tc.append_attribute("time") = std::to_string(c.seconds).c_str();
                std::string body;
                CaseLines(body, c, "");
                if (c.status == CheckStatus::Failed) {
                    pugi::xml_node f = tc.append_child("failure");
                    f.append_attribute("type") = "wrong answer";
                    f.append_attribute("message") = OneLine(c).c_str();
                    f.text() = CleanText(body).c_str();
                } else if (c.status == CheckStatus::NotRun) {
                    tc.append_child("skipped").text() = CleanText(s.stopped).c_str();
                } else if (c.status != CheckStatus::Passed) {
                    pugi::xml_node e = tc.append_child("error");
                    e.append_attribute("type") = CheckStatusName(c.status);
                    e.append_attribute("message") = OneLine(c).c_str();
                    e.text() = CleanText(body).c_str();
                }
            }
            if (!s.output.empty()) suite.append_child("system-out").text() = CleanText(s.output).c_str();
        }
        root.append_attribute("tests") = std::to_string(tests).c_str();
        root.append_attribute("failures") = std::to_string(failures).c_str();
        root.append_attribute("errors") = std::to_string(errors).c_str();
        root.append_attribute("time") = std::to_string(g.seconds).c_str();
        std::ostringstream out;
        doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
        return out.str();
    }

    std::string GradeJson(const Grade& g) {
        using nlohmann::json;
        json root;
        root["student"] = CleanText(g.studentDir);
        root["requiredPassed"] = g.RequiredPassed();
        root["exitCode"] = static_cast<int>(g.Exit());
        root["seconds"] = g.seconds;
        root["limits"] = {{"cpuSeconds", g.limits.cpuSeconds},
                          {"wallSeconds", g.limits.wallSeconds},
                          {"addressSpaceMiB", g.limits.sanitized ? json(nullptr) : json(g.limits.addressSpaceMiB)},
                          {"sanitized", g.limits.sanitized}};
        json sections = json::array();
        for (const SectionResult& s : g.sections) {
            json js;
            js["id"] = s.def->id;
            js["title"] = s.def->title;
            js["kind"] = SectionKindName(s.def->kind);
            js["functions"] = s.def->functions;
            js["passed"] = s.Passed();
            js["total"] = s.checks.size();
            js["seconds"] = s.seconds;
            if (!s.stopped.empty()) js["stopped"] = CleanText(s.stopped);
            json checks = json::array();
            for (const CheckResult& c : s.checks) {
                json jc{{"id", c.id}, {"title", c.title}, {"status", CheckStatusName(c.status)}, {"seconds", c.seconds}};
                if (c.status != CheckStatus::Passed) {
                    jc["function"] = CleanText(c.function);
                    jc["case"] = CleanText(c.report.name);
                    jc["cast"] = CleanText(c.report.cast);
                    jc["object"] = CleanText(c.report.object);
                    jc["expected"] = CleanText(c.report.expected);
                    jc["got"] = CleanText(c.report.got);
                    if (!c.report.note.empty()) jc["note"] = CleanText(c.report.note);
                }
                checks.push_back(jc);
            }
            js["checks"] = checks;
            sections.push_back(js);
        }
        root["sections"] = sections;
        return root.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
    }
}
