#include "FuzzTargets.h"

#include "ScriptParser.h"
#include "ScriptRunner.h"

#include <cstdlib>
#include <string_view>

using namespace NCL::CSC8503;
using namespace NCL::Maths;

int NCL::Fuzz::ScriptTarget(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ScriptParseResult parsed = ParseScript(text, "fuzz.txt");
    if (!parsed.Ok()) {
        if (!parsed.script.commands.empty() || parsed.ErrorText().empty()) {
            std::abort();   // a failed parse has messages and no commands
        }
        return 0;
    }
    if (parsed.script.commands.empty() || parsed.script.windowWidth < 1 || parsed.script.windowHeight < 1) {
        std::abort();
    }
    ScriptRunner runner(std::move(parsed.script));
    const std::int64_t total = runner.TotalFrames();
    if (total < 0) {
        std::abort();
    }
    InputState input;
    ScriptFrame frame;
    std::int64_t run = 0;
    while (run < MaxRunFrames && runner.NextFrame(input, frame)) {
        if (frame.index != run || frame.after.size() > runner.GetScript().commands.size()) {
            std::abort();
        }
        ++run;
    }
    if (run < MaxRunFrames && (run != total || !runner.Finished())) {
        std::abort();   // TotalFrames() must agree with the frames actually run
    }
    return 0;
}
