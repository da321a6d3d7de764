#include "GradePage.h"

#include "HtmlText.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace NCL::CSC8503::Grader {
    bool ClickPair::Differs() const {
        if (!student.present || !reference.present) return student.present != reference.present;
        if (student.object != reference.object) return true;
        return !student.object.empty() && std::fabs(student.distance - reference.distance) > 1e-2;
    }

    namespace {
        // HTML text and attribute values, control characters and malformed UTF-8 made visible.
        std::string Esc(const std::string& text) { return HtmlText(CleanText(text)); }
        std::string Pct(double v) {
            char t[32];
            std::snprintf(t, sizeof t, "%.3f%%", v);
            return t;
        }
        std::string N(double v) {
            char t[32];
            std::snprintf(t, sizeof t, "%.4g", v);
            return t;
        }

        // After HtmlBaseStyle: the grade's cases, picture pairs and marks.
        const char* Style = R"(
tr.bad{background:#fdecea}
pre{white-space:pre-wrap;margin:4px 0;background:#fff;border:1px solid var(--line);border-radius:4px;padding:6px}
.kind{font-size:12px;color:var(--soft);text-transform:uppercase;letter-spacing:.04em}.about{color:var(--soft)}
dl.case{display:grid;grid-template-columns:max-content 1fr;gap:2px 12px;margin:6px 0}dl.case dt{color:var(--soft)}dl.case dd{margin:0;font:13px/1.4 ui-monospace,monospace;white-space:pre-wrap}
.pair{display:grid;grid-template-columns:1fr 1fr;gap:8px;margin:8px 0 18px}.click-pair.differs{outline:3px solid var(--bad);outline-offset:4px;border-radius:6px}
.mark{position:absolute;width:30px;height:30px;margin:-15px 0 0 -15px;border:3px solid;border-radius:50%}
.mark.student{border-color:#ff1744;box-shadow:0 0 0 2px #fff}.mark.reference{border-color:#00e676;box-shadow:0 0 0 2px #000}
.mark.student b{top:22px}.mark b{position:absolute;left:32px;top:-14px;white-space:nowrap;font:bold 12px system-ui;background:#000c;color:#fff;padding:1px 4px;border-radius:3px}
@media (max-width:700px){.pair{grid-template-columns:1fr}}
)";

        void CaseList(std::string& h, const CheckResult& c) {
            const CaseReport& r = c.report;
            h += "<dl class=\"case\">";
            auto row = [&](const char* label, const std::string& v) {
                if (!v.empty()) h += std::string("<dt>") + label + "</dt><dd>" + Esc(v) + "</dd>";
            };
            row("case", r.name);
            row("cast", r.cast);
            row("at", r.object);
            row("expected", r.expected);
            row("got", r.got);
            if (c.status != CheckStatus::Passed && !c.function.empty()) row("function", c.function);
            row("note", r.note);
            h += "</dl>";
        }

        void SectionBlock(std::string& h, const SectionResult& s) {
            const bool pass = s.AllPassed();
            h += "<section id=\"section-" + Esc(s.def->id) + "\"><div class=\"kind\">" + Esc(SectionKindName(s.def->kind)) +
                 "</div><h2>" + Esc(s.def->title) + " <span class=\"" + (pass ? "pass" : "fail") + "\">" +
                 std::to_string(s.Passed()) + "/" + std::to_string(s.checks.size()) + "</span></h2><p class=\"about\">" +
                 Esc(s.def->about) + " Functions: <code>" + Esc(s.def->functions) + "</code>.</p>";
            if (!s.stopped.empty()) h += "<p class=\"fail\">Stopped: " + Esc(s.stopped) + "</p>";
            h += "<div class=\"wide\"><table><thead><tr><th>check</th><th>result</th><th>what went wrong</th></tr></thead><tbody>";
            for (const CheckResult& c : s.checks) {
                const bool ok = c.status == CheckStatus::Passed;
                h += std::string("<tr class=\"check ") + (ok ? "ok" : "bad") + "\" id=\"check-" + Esc(s.def->id) + "-" +
                     Esc(c.id) + "\"><td>" + Esc(c.title) + "</td><td class=\"" + (ok ? "pass" : "fail") + "\">" +
                     CheckStatusName(c.status) + "</td><td>";
                if (!ok) CaseList(h, c);
                h += "</td></tr>";
            }
            h += "</tbody></table></div>";
            if (!s.output.empty()) h += "<details><summary>what the code printed</summary><pre>" + Esc(s.output) + "</pre></details>";
            h += "</section>";
        }

        std::string AnswerText(const ClickPair::Answer& a) {
            if (!a.present) return "no ray logged (the run stopped?)";
            if (a.object.empty()) return "nothing (a miss)";
            return "'" + a.object + "' at distance " + N(a.distance) + ", point (" + N(a.point[0]) + ", " + N(a.point[1]) +
                   ", " + N(a.point[2]) + ")";
        }

        void Figure(std::string& h, const Pictures& p, const ClickPair& c, bool student) {
            const std::string folder = student ? p.studentFolder : p.referenceFolder;
            const ClickPair::Answer& mine = student ? c.student : c.reference;
            const std::string src = folder + "/" + c.screenshot;
            h += std::string("<figure class=\"") + (student ? "student" : "reference") + "\"><a class=\"shot\" href=\"" +
                 HtmlUrl(src) + "\"><img src=\"" + HtmlUrl(src) + "\" alt=\"" + Esc(src) + "\" width=\"" + std::to_string(p.width) +
                 "\" height=\"" + std::to_string(p.height) + "\">";
            h += "<span class=\"click\" title=\"click at " + N(c.x) + ", " + N(c.y) + "\" style=\"left:" +
                 Pct(100.0 * c.x / p.width) + ";top:" + Pct(100.0 * c.y / p.height) + "\"></span>";
            // Each picture marks its own hit; the student's also marks where the reference's hit is.
            auto mark = [&](const ClickPair::Answer& a, bool isStudent) {
                if (!a.present || a.object.empty() || !a.onScreen) return;
                h += std::string("<span class=\"mark ") + (isStudent ? "student" : "reference") + "\" style=\"left:" +
                     Pct(100.0 * a.px / p.width) + ";top:" + Pct(100.0 * a.py / p.height) + "\"><b>" +
                     (isStudent ? "yours: " : "expected: ") + Esc(a.object) + "</b></span>";
            };
            if (student && c.Differs()) mark(c.reference, false);
            mark(mine, student);
            h += std::string("</a><figcaption><b>") + (student ? "your code" : "the reference") + "</b>: " +
                 Esc(AnswerText(mine)) + "</figcaption></figure>";
        }

        void PictureBlock(std::string& h, const Pictures& p) {
            h += "<section id=\"pictures\"><h2>The tutorial's scene, clicked</h2><p class=\"about\">The same clicks "
                 "with your code (left) and the reference (right); the demo draws each mouse ray. A red frame marks "
                 "a click where your code selected something else; the red ring is your hit point, the green ring "
                 "the expected one. Full runs: <a href=\"" + HtmlUrl(p.studentFolder + "/report.html") +
                 "\">your demo's report</a>, <a href=\"" + HtmlUrl(p.referenceFolder + "/report.html") +
                 "\">the reference's</a>.</p>";
            if (!p.problem.empty()) h += "<p class=\"fail\">" + Esc(p.problem) + "</p>";
            std::vector<const ClickPair*> order;  // the clicks that differ first
            for (const ClickPair& c : p.clicks) {
                if (c.Differs()) order.push_back(&c);
            }
            for (const ClickPair& c : p.clicks) {
                if (!c.Differs()) order.push_back(&c);
            }
            for (const ClickPair* cp : order) {
                const ClickPair& c = *cp;
                h += std::string("<div class=\"click-pair") + (c.Differs() ? " differs" : "") + "\"><h3>Click at (" +
                     N(c.x) + ", " + N(c.y) + "), script line " + std::to_string(c.line) + ": " +
                     (c.Differs() ? "<span class=\"fail\">your selection differs</span>" : "<span class=\"pass\">the same</span>") +
                     "</h3><div class=\"pair\">";
                Figure(h, p, c, true);
                Figure(h, p, c, false);
                h += "</div></div>";
            }
            h += "</section>";
        }
    }

    std::string GradePageHtml(const Grade& g, const Pictures* pictures) {
        std::string h;
        const bool pass = g.RequiredPassed();
        h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
             "content=\"width=device-width, initial-scale=1\"><title>Grade: " + Esc(g.studentDir) +
             "</title><style>" + HtmlBaseStyle + Style + "</style></head><body>";
        h += "<header><h1>Raycasting tutorial: grade <span class=\"" + std::string(pass ? "pass" : "fail") + "\">" +
             (pass ? "required sections pass" : "required sections fail") + "</span></h1><p><code>" + Esc(g.studentDir) +
             "</code>, exit code " + std::to_string(static_cast<int>(g.Exit())) + ".</p><nav><a href=\"#summary\">summary</a>";
        if (pictures) h += " &middot; <a href=\"#pictures\">pictures</a>";
        for (const SectionResult& s : g.sections) h += " &middot; <a href=\"#section-" + Esc(s.def->id) + "\">" + Esc(s.def->id) + "</a>";
        h += "</nav></header>";

        h += "<section id=\"summary\"><h2>Summary</h2><div class=\"wide\"><table><thead><tr><th>section</th><th>kind</th>"
             "<th>functions</th><th class=\"num\">checks</th><th>verdict</th></tr></thead><tbody>";
        for (const SectionResult& s : g.sections) {
            const bool ok = s.AllPassed();
            h += std::string("<tr class=\"section ") + (ok ? "ok" : "bad") + "\"><td><a href=\"#section-" + Esc(s.def->id) +
                 "\">" + Esc(s.def->title) + "</a></td><td>" + Esc(SectionKindName(s.def->kind)) + "</td><td><code>" +
                 Esc(s.def->functions) + "</code></td><td class=\"num\">" + std::to_string(s.Passed()) + "/" +
                 std::to_string(s.checks.size()) + "</td><td class=\"" + (ok ? "pass" : "fail") + "\">" +
                 (ok ? "pass" : "fail") + "</td></tr>";
        }
        char limits[200];
        std::snprintf(limits, sizeof limits,
                      "Each section ran in its own process with %g s of CPU time and %g s of wall clock%s; %.2f s in all.",
                      g.limits.cpuSeconds, g.limits.wallSeconds,
                      g.limits.sanitized ? ", built with AddressSanitizer and UBSan"
                                         : (", " + std::to_string(g.limits.addressSpaceMiB) + " MiB of address space").c_str(),
                      g.seconds);
        h += "</tbody></table></div><p class=\"about\">" + Esc(limits) + " Distances and points match within 0.001 "
             "units (0.01% beyond 10 units); a miss must leave the RayCollision exactly as it was.</p></section>";
        // What needs the reader first: the failing sections, the pictures, then what passed.
        for (const SectionResult& s : g.sections) {
            if (!s.AllPassed()) SectionBlock(h, s);
        }
        if (pictures) PictureBlock(h, *pictures);
        for (const SectionResult& s : g.sections) {
            if (s.AllPassed()) SectionBlock(h, s);
        }
        h += "</body></html>\n";
        return h;
    }
}
