#pragma once
// --report: report.html, one self-contained page about the run (no network; pictures and the
// video referenced by name inside --out). Frames are numbered as in events.jsonl, from 1.
#include "RunRecord.h"

#include <string>

namespace NCL::CSC8503 {
    // The page: sections #summary, #pictures (figure.capture), #expectations (tr.expect.pass,
    // tr.expect.fail), #script, #timeline (one row "frame-N" per frame a line ran on) and #rays
    // (tr.ray). On load it marks <body> with data-images, data-images-broken and data-overflow-x.
    std::string ReportHtml(const RunRecord& run);
}
