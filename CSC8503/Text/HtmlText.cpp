#include "HtmlText.h"

namespace NCL::CSC8503 {
    std::string HtmlText(std::string_view text) {
        std::string out;
        out.reserve(text.size());
        for (const char c : text) {
            switch (c) {
                case '&': out += "&amp;"; break;
                case '<': out += "&lt;"; break;
                case '>': out += "&gt;"; break;
                case '"': out += "&quot;"; break;
                case '\'': out += "&#39;"; break;
                default: out += c;
            }
        }
        return out;
    }

    std::string HtmlUrl(std::string_view name) {
        static const char* hex = "0123456789ABCDEF";
        std::string out;
        for (const unsigned char c : name) {
            if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
                c == '.' || c == '~' || c == '/') {
                out += static_cast<char>(c);
            } else {
                out += '%';
                out += hex[c >> 4];
                out += hex[c & 15];
            }
        }
        return HtmlText(out);
    }

    const char* const HtmlBaseStyle = R"(
:root{--ok:#1b7a35;--bad:#b3261e;--ink:#1d1d1f;--soft:#5f6368;--line:#dadce0}
*{box-sizing:border-box}body{margin:0;font:15px/1.45 system-ui,sans-serif;color:var(--ink);background:#fafafa}
header,section{max-width:1240px;margin:0 auto;padding:12px 16px}h1{font-size:22px;margin:8px 0}h2{font-size:18px;margin:18px 0 8px}
table{border-collapse:collapse;width:100%;background:#fff}th,td{border-bottom:1px solid var(--line);padding:4px 8px;text-align:left;vertical-align:top}
th{background:#f1f3f4;position:sticky;top:0}.wide{overflow-x:auto}.num{text-align:right;font-variant-numeric:tabular-nums}
.pass{color:var(--ok)}.fail{color:var(--bad)}code,pre{font:13px/1.4 ui-monospace,monospace}
figure{margin:0;background:#fff;border:1px solid var(--line);border-radius:6px;padding:6px}figure .shot{position:relative;display:block}
figure img{display:block;width:100%;height:auto}figcaption{font-size:13px;color:var(--soft)}
.click{position:absolute;width:14px;height:14px;margin:-7px 0 0 -7px;border:2px solid #ff0;border-radius:50%;box-shadow:0 0 0 2px #000}
)";
}
