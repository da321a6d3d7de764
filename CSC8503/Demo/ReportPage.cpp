#include "ReportPage.h"

#include "HtmlText.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

using namespace NCL::CSC8503;

namespace {
    std::string Number(double v, const char* format = "%.4g") {
        char text[48];
        std::snprintf(text, sizeof text, format, v);
        return text;
    }

    std::string Hex(std::uint32_t v) {
        char text[16];
        std::snprintf(text, sizeof text, "0x%08x", v);
        return text;
    }

    std::string FrameLink(std::int64_t frame) {
        const std::string f = std::to_string(frame);
        return "<a class=\"frame-link\" href=\"#frame-" + f + "\">frame " + f + "</a>";
    }
    std::string LineLink(int line) {
        const std::string l = std::to_string(line);
        return "<a class=\"line-link\" href=\"#line-" + l + "\">line " + l + "</a>";
    }

    // After HtmlBaseStyle: the report's summary, script, strips, comparisons, slider and video.
    const char* Style = R"(
tr.fail{background:#fdecea}
.summary{display:grid;grid-template-columns:repeat(auto-fill,minmax(170px,1fr));gap:8px}.summary div{background:#fff;border:1px solid var(--line);border-radius:6px;padding:8px}
.summary b{display:block;font-size:20px}ol.script{background:#fff;border:1px solid var(--line);padding:6px 6px 6px 52px;margin:0;overflow-x:auto}
ol.script li{white-space:pre;font:13px/1.5 ui-monospace,monospace}ol.script li:target,tr:target,figure:target{background:#fff3c4}
ol.script .frame-link{float:right;font:12px system-ui;margin-left:12px}.strip{display:grid;grid-template-columns:repeat(auto-fill,minmax(240px,1fr));gap:12px}
.compare{display:grid;grid-template-columns:repeat(auto-fit,minmax(200px,1fr));gap:8px;margin:6px 0}.compare img{width:100%}
.slider{position:relative;max-width:640px}.slider img{display:block;width:100%}.slider .top{position:absolute;inset:0;clip-path:inset(0 50% 0 0)}
.slider input{width:100%}video{width:640px;max-width:100%;height:auto;background:#000}th.sortable{cursor:pointer}th.sortable:after{content:" \2195";color:var(--soft)}
@media (max-width:600px){body{font-size:14px}.strip{grid-template-columns:1fr 1fr}th,td{padding:3px 4px}}
)";

    const char* Script = R"(
document.querySelectorAll('table.sortable').forEach(t=>{t.querySelectorAll('th').forEach((th,i)=>{th.classList.add('sortable');
th.addEventListener('click',()=>{const body=t.tBodies[0],rows=[...body.rows],up=th.dataset.dir!=='up';th.dataset.dir=up?'up':'down';
const key=r=>{const c=r.cells[i];const v=c.dataset.sort!==undefined?c.dataset.sort:c.textContent;const n=parseFloat(v);return isNaN(n)?v:n;};
rows.sort((a,b)=>{const x=key(a),y=key(b);const r=(typeof x==='number'&&typeof y==='number')?x-y:String(x).localeCompare(String(y));return up?r:-r;});
rows.forEach(r=>body.appendChild(r));});});});
document.querySelectorAll('.slider input').forEach(s=>{const top=s.parentNode.querySelector('.top');
const set=()=>{top.style.clipPath='inset(0 '+(100-s.value)+'% 0 0)';};s.addEventListener('input',set);set();});
window.addEventListener('load',()=>{let ok=0,bad=0;for(const i of document.images){if(i.complete&&i.naturalWidth>0)ok++;else bad++;}
document.body.dataset.images=document.images.length;document.body.dataset.imagesBroken=bad;document.body.dataset.imagesLoaded=ok;
document.body.dataset.overflowX=document.documentElement.scrollWidth>window.innerWidth+1;});
)";

    void Summary(std::string& h, const RunRecord& run) {
        int screenshots = 0, pickmaps = 0;
        for (const RecordedCapture& c : run.captures) ++(c.pickmap ? pickmaps : screenshots);
        auto cell = [&](const std::string& label, const std::string& value, const char* cls = "") {
            h += std::string("<div class=\"") + cls + "\"><b>" + value + "</b>" + label + "</div>";
        };
        h += "<section id=\"summary\"><h2>Summary</h2><div class=\"summary\">";
        cell("frames", std::to_string(run.frames));
        cell("rays", std::to_string(run.rays.size()));
        cell("screenshots", std::to_string(screenshots));
        cell("pick maps", std::to_string(pickmaps));
        cell("expectations passed", std::to_string(run.Passed()), "pass");
        cell("expectations failed", std::to_string(run.Failed()), run.Failed() > 0 ? "fail" : "");
        cell("window", std::to_string(run.width) + "x" + std::to_string(run.height));
        cell("seconds", Number(run.seconds, "%.2f"));
        h += "</div><p>Backend: <code>" + HtmlText(run.backend) + "</code>, MSAA " + std::to_string(run.msaa) +
             ", started " + HtmlText(run.timestamp) + ".</p>";
        if (!run.msaaNote.empty()) {
            h += "<p id=\"msaa-note\">MSAA: " + HtmlText(run.msaaNote) + ".</p>";
        }
        if (!run.video.empty()) {
            std::string poster;
            for (const RecordedCapture& c : run.captures) {
                if (!c.pickmap) {
                    poster = " poster=\"" + HtmlUrl(c.name) + "\"";
                    break;
                }
            }
            h += "<p><video id=\"video\" controls muted playsinline preload=\"metadata\"" + poster + " width=\"" +
                 std::to_string(run.width) + "\" height=\"" + std::to_string(run.height) + "\" src=\"" + HtmlUrl(run.video) +
                 "\"></video><br><a href=\"" + HtmlUrl(run.video) + "\">" + HtmlText(run.video) + "</a></p>";
        }
        h += "</section>";
    }

    void ScriptListing(std::string& h, const RunRecord& run) {
        h += "<section id=\"script\"><h2>Script <code>" + HtmlText(run.scriptFile) + "</code></h2><ol class=\"script\">";
        for (std::size_t i = 0; i < run.scriptLines.size(); ++i) {
            const std::int64_t frame = i < run.lineFrame.size() ? run.lineFrame[i] : -1;
            h += "<li id=\"line-" + std::to_string(i + 1) + "\">";
            if (frame >= 0) h += FrameLink(frame);
            h += HtmlText(run.scriptLines[i]) + "</li>";
        }
        h += "</ol></section>";
    }

    void Timeline(std::string& h, const RunRecord& run) {
        std::map<std::int64_t, std::vector<int>> lines;
        for (std::size_t i = 0; i < run.lineFrame.size(); ++i) {
            if (run.lineFrame[i] >= 0) lines[run.lineFrame[i]].push_back(static_cast<int>(i + 1));
        }
        std::map<std::int64_t, int> rays;
        for (const RayEvent& r : run.rays) ++rays[r.frame];
        std::map<std::int64_t, std::vector<std::size_t>> captures;  // frame -> its pictures, in order
        for (std::size_t c = 0; c < run.captures.size(); ++c) captures[run.captures[c].frame].push_back(c);
        h += "<section id=\"timeline\"><h2>Frames</h2><div class=\"wide\"><table><thead><tr><th>frame</th><th>script "
             "lines</th><th>rays</th><th>pictures</th></tr></thead><tbody>";
        for (const auto& [frame, ls] : lines) {
            h += "<tr id=\"frame-" + std::to_string(frame) + "\"><td class=\"num\">" + std::to_string(frame) + "</td><td>";
            for (const int l : ls) h += LineLink(l) + " ";
            h += "</td><td class=\"num\">" + std::to_string(rays.count(frame) ? rays[frame] : 0) + "</td><td>";
            if (const auto shots = captures.find(frame); shots != captures.end()) {
                for (const std::size_t c : shots->second) {
                    h += "<a href=\"#capture-" + std::to_string(c) + "\">" + HtmlText(run.captures[c].name) + "</a> ";
                }
            }
            h += "</td></tr>";
        }
        h += "</tbody></table></div></section>";
    }

    void FilmStrip(std::string& h, const RunRecord& run) {
        h += "<section id=\"pictures\"><h2>Pictures</h2><div class=\"strip\">";
        for (std::size_t c = 0; c < run.captures.size(); ++c) {
            const RecordedCapture& shot = run.captures[c];
            h += "<figure class=\"capture\" id=\"capture-" + std::to_string(c) + "\" data-name=\"" + HtmlText(shot.name) +
                 "\"><a class=\"shot\" href=\"" + HtmlUrl(shot.name) + "\"><img src=\"" + HtmlUrl(shot.name) + "\" alt=\"" +
                 HtmlText(shot.name) + "\" width=\"" + std::to_string(run.width) + "\" height=\"" +
                 std::to_string(run.height) + "\">";
            for (const NCL::Maths::Vector2& p : shot.clicks) {
                h += "<span class=\"click\" title=\"click at " + Number(p.x) + ", " + Number(p.y) + "\" style=\"left:" +
                     Number(100.0 * p.x / run.width) + "%;top:" + Number(100.0 * p.y / run.height) + "%\"></span>";
            }
            h += "</a><figcaption><b>" + HtmlText(shot.name) + "</b> " + (shot.pickmap ? "pick map" : "screenshot") +
                 ", " + LineLink(shot.line) + ", " + FrameLink(shot.frame) + "</figcaption></figure>";
        }
        h += "</div></section>";
    }

    void Expectations(std::string& h, const RunRecord& run) {
        h += "<section id=\"expectations\"><h2>Expectations: " + std::to_string(run.Passed()) + " passed, " +
             std::to_string(run.Failed()) +
             " failed</h2><div class=\"wide\"><table class=\"sortable\"><thead><tr><th>line</th><th>expect</th><th>"
             "result</th><th>found, expected</th><th>frame</th><th>ms</th></tr></thead><tbody>";
        for (const RecordedExpectation& e : run.expectations) {
            const char* result = e.passed ? "pass" : "fail";
            h += std::string("<tr class=\"expect ") + result + "\" id=\"expect-line-" + std::to_string(e.line) +
                 "\"><td class=\"num\" data-sort=\"" + std::to_string(e.line) + "\">" + LineLink(e.line) +
                 "</td><td><code>" + HtmlText(e.text) + "</code></td><td class=\"" + result + "\">" + result +
                 "</td><td>" + HtmlText(e.why);
            if (e.pictures.size() >= 2) {
                const std::string& actual = e.pictures[0];
                const std::string& expected = e.pictures[1];
                h += "<div class=\"compare\">";
                for (const std::string& p : e.pictures) {
                    h += "<figure><a href=\"" + HtmlUrl(p) + "\"><img src=\"" + HtmlUrl(p) + "\" alt=\"" + HtmlText(p) +
                         "\"></a><figcaption>" + HtmlText(p) + "</figcaption></figure>";
                }
                h += "</div><div class=\"slider\"><img src=\"" + HtmlUrl(expected) + "\" alt=\"expected\"><img class=\"top\" src=\"" +
                     HtmlUrl(actual) + "\" alt=\"actual\"><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" "
                     "aria-label=\"actual (left) against expected (right)\"></div>";
            }
            h += "</td><td class=\"num\">" + FrameLink(e.frame) + "</td><td class=\"num\">" +
                 Number(e.seconds * 1000.0, "%.3f") + "</td></tr>";
        }
        h += "</tbody></table></div></section>";
    }

    void Rays(std::string& h, const RunRecord& run) {
        h += "<section id=\"rays\"><h2>Rays: " + std::to_string(run.rays.size()) +
             "</h2><div class=\"wide\"><table class=\"sortable\"><thead><tr><th>frame</th><th>source</th><th>pixel</th>"
             "<th>hit</th><th>distance</th><th>layer mask</th><th>origin</th><th>direction</th></tr></thead><tbody>";
        for (const RayEvent& r : run.rays) {
            const NCL::Maths::Vector3 o = r.ray.GetPosition();
            const NCL::Maths::Vector3 d = r.ray.GetDirection();
            const bool mouse = r.source == RayEvent::Source::Mouse;
            h += "<tr class=\"ray\"><td class=\"num\">" + std::to_string(r.frame) + "</td><td>" +
                 RayEventSourceName(r.source) + "</td><td>" +
                 (mouse ? Number(r.mousePixel.x) + ", " + Number(r.mousePixel.y) : std::string("-")) + "</td><td>" +
                 (r.hit ? HtmlText(r.objectName) : std::string("<i>miss</i>")) + "</td><td class=\"num\">" +
                 (r.hit ? Number(r.collision.rayDistance, "%.6g") : std::string("")) + "</td><td><code>" + Hex(r.layerMask) + "</code></td><td><code>" + Number(o.x) + " " +
                 Number(o.y) + " " + Number(o.z) + "</code></td><td><code>" + Number(d.x) + " " + Number(d.y) + " " +
                 Number(d.z) + "</code></td></tr>";
        }
        h += "</tbody></table></div></section>";
    }
}

std::string NCL::CSC8503::ReportHtml(const RunRecord& run) {
    const std::string title = std::filesystem::path(run.scriptFile).filename().string();
    std::string h;
    h.reserve(16384 + run.rays.size() * 400);
    h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
         "content=\"width=device-width, initial-scale=1\"><title>" +
         HtmlText(title) + ": csc8503-demo report</title><style>" + HtmlBaseStyle + Style + "</style></head><body>";
    h += "<header><h1>" + HtmlText(title) + " <span class=\"" + (run.Failed() > 0 ? "fail" : "pass") + "\">" +
         (run.Failed() > 0 ? "failed" : "passed") + "</span></h1><nav><a href=\"#summary\">summary</a> &middot; "
         "<a href=\"#pictures\">pictures</a> &middot; <a href=\"#expectations\">expectations</a> &middot; "
         "<a href=\"#script\">script</a> &middot; <a href=\"#timeline\">frames</a> &middot; <a href=\"#rays\">rays</a>"
         "</nav></header>";
    Summary(h, run);
    FilmStrip(h, run);
    Expectations(h, run);
    ScriptListing(h, run);
    Timeline(h, run);
    Rays(h, run);
    h += std::string("<script>") + Script + "</script></body></html>\n";
    return h;
}
