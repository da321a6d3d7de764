#include "RunRecord.h"

#include <algorithm>
#include <ctime>

using namespace NCL::CSC8503;

int RunRecord::Passed() const {
    return static_cast<int>(std::count_if(expectations.begin(), expectations.end(),
                                          [](const RecordedExpectation& e) { return e.passed; }));
}

int RunRecord::Failed() const { return static_cast<int>(expectations.size()) - Passed(); }

void RunRecord::SetScript(const std::string& file, const std::string& source) {
    scriptFile = file;
    scriptLines.clear();
    std::size_t start = 0;
    while (start < source.size()) {
        std::size_t end = source.find('\n', start);
        if (end == std::string::npos) end = source.size();
        std::string line = source.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        scriptLines.push_back(std::move(line));
        start = end + 1;
    }
    lineFrame.assign(scriptLines.size(), -1);
}

void RunRecord::LineRan(int line, std::int64_t frame) {
    if (line >= 1 && static_cast<std::size_t>(line) <= lineFrame.size() && lineFrame[line - 1] < 0) {
        lineFrame[line - 1] = frame;
    }
}

std::string NCL::CSC8503::UtcTimestamp() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}
