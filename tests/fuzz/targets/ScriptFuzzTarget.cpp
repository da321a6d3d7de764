#include "FuzzTargets.h"

#include "ScriptParser.h"
#include "ScriptRunner.h"

#include <string_view>

int NCL::Fuzz::ScriptTarget(const std::uint8_t* data, std::size_t size) {
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ScriptParseResult parsed = ParseScript(text, "fuzz.txt");
    if (!parsed.Ok()) {
        if (!parsed.script.commands.empty() || parsed.ErrorText().empty()) {
            return Fail("a failed parse has commands or no message");
        }
        return 0;
    }
    if (parsed.script.commands.empty() || parsed.script.windowWidth < 1 || parsed.script.windowHeight < 1) {
        return Fail("a parsed script has no commands or a bad window");
    }
    ScriptRunner runner(std::move(parsed.script));
    const std::int64_t total = runner.TotalFrames();
    if (total < 0) {
        return Fail("TotalFrames() is negative");
    }
    InputState input;
    ScriptFrame frame;
    std::int64_t run = 0;
    while (run < MaxRunFrames && runner.NextFrame(input, frame)) {
        if (runner.FramesRun() != run + 1 || frame.after.size() > runner.GetScript().commands.size()) {
            return Fail("a frame index or its after-list is wrong");
        }
        ++run;
    }
    if (run < MaxRunFrames && (run != total || !runner.Finished())) {
        return Fail("TotalFrames() disagrees with the frames run");
    }
    return 0;
}
