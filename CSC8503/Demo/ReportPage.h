#pragma once
// --report: report.html in --out, one self-contained page about the run (no network: CSS and
// script inline, pictures and the video referenced by their names inside --out, relative to the
// page). Sections, each with an id the browser test looks for:
//   #summary       backend, window, frames, rays, pictures, expectations passed/failed, time,
//                  and the video when there is one (its poster the first screenshot)
//   #pictures      a film strip of every screenshot and pick map (figure.capture), each opening
//                  full size, with its script line and the clicks of its frame marked on it
//   #expectations  every expect line (tr.expect.pass / tr.expect.fail): found and expected;
//                  failed image checks show expected, actual and diff side by side, and a slider
//                  over expected and actual
//   #script        the script with line numbers; each line that ran links to its frame
//   #timeline      one row per frame a line ran on (id "frame-N"): its lines, rays and pictures
//   #rays          every ray (tr.ray): frame, source, pixel, hit object, distance, layer mask,
//                  origin, direction; click a column heading to sort
// Frames are the script's, numbered from 0 (ScriptRunner.h); events.jsonl's "frame" counts the
// game's updates from 1, so its frame 3 is the report's frame 2.
// On load the page marks <body> with data-images (how many) and data-images-broken (how many
// failed to load), and data-overflow-x ("true" when the page is wider than the window: the
// narrow-screen check), for tests and for a reader who wonders.
#include "RunRecord.h"

#include <string>

namespace NCL::CSC8503 {
    std::string ReportHtml(const RunRecord& run);
}
