// The runner: frame counts and each command's effect on the input state, frame by frame.
#include "ScriptRunner.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using NCL::Maths::Vector2;

namespace ScriptRunnerTests {
    struct Record {
        InputState input;
        std::int64_t framesRun = 0;               // FramesRun() once NextFrame gave the frame
        int sourceLine = 0;                       // 0: the trailing frame
        std::vector<std::string_view> before;     // keywords of the frame's `before` commands
        std::vector<int> afterLines;              // lines of the observers run after the frame
    };

    Script Parse(std::string_view text) {
        ScriptParseResult r = ParseScript(text, "run.txt");
        EXPECT_TRUE(r.Ok()) << r.ErrorText();
        return std::move(r.script);
    }

    // Every frame of the script, checking that TotalFrames agrees with what NextFrame gives.
    std::vector<Record> RunScript(std::string_view text) {
        ScriptRunner runner(Parse(text));
        std::vector<Record> frames;
        InputState input;
        ScriptFrame frame;
        while (runner.NextFrame(input, frame)) {
            Record r;
            r.input = input;
            r.framesRun = runner.FramesRun();
            r.sourceLine = frame.source ? PlaceOf(*frame.source).line : 0;
            for (const ScriptCommand* c : frame.before) {
                r.before.push_back(ScriptCommandName(*c));
            }
            for (const ScriptCommand* c : frame.after) {
                r.afterLines.push_back(PlaceOf(*c).line);
            }
            EXPECT_EQ(frame.dt, ScriptFrameTime);
            frames.push_back(std::move(r));
        }
        EXPECT_TRUE(runner.Finished());
        EXPECT_EQ(runner.TotalFrames(), static_cast<std::int64_t>(frames.size()));
        EXPECT_EQ(runner.FramesRun(), runner.TotalFrames());
        for (std::size_t i = 0; i < frames.size(); ++i) {
            EXPECT_EQ(frames[i].framesRun, static_cast<std::int64_t>(i) + 1);
        }
        return frames;
    }

    bool Pressed(const Record& r, KeyboardKeys k) { return r.input.keyboard.KeyPressed(k); }
    bool Held(const Record& r, KeyboardKeys k) { return r.input.keyboard.KeyHeld(k); }
    bool Down(const Record& r, KeyboardKeys k) { return r.input.keyboard.KeyDown(k); }
    bool Clicked(const Record& r) { return r.input.mouse.ButtonPressed(MouseButtons::LEFT); }
}

using namespace ScriptRunnerTests;

TEST(ScriptRunner, TapThenWait_IsThreeFramesPressedOnlyOnTheFirst) {
    const auto f = RunScript("tap Q\nwait 2\n");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::Q));
    EXPECT_TRUE(Down(f[0], KeyboardKeys::Q));
    for (int i = 1; i < 3; ++i) {
        EXPECT_FALSE(Down(f[i], KeyboardKeys::Q)) << i;
        EXPECT_FALSE(Pressed(f[i], KeyboardKeys::Q)) << i;
    }
}

TEST(ScriptRunner, PressWaitRelease_DownPressedThenHeldThenUp) {
    // frames 0..2: W down (pressed, held, held); frame 3: shows the release for the screenshot.
    const auto f = RunScript("press W\nwait 3\nrelease W\nscreenshot a.png\n");
    ASSERT_EQ(f.size(), 4u);
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::W));
    EXPECT_FALSE(Held(f[0], KeyboardKeys::W));
    for (int i = 1; i < 3; ++i) {
        EXPECT_TRUE(Held(f[i], KeyboardKeys::W)) << i;
        EXPECT_FALSE(Pressed(f[i], KeyboardKeys::W)) << i;
    }
    EXPECT_FALSE(Down(f[3], KeyboardKeys::W));
    EXPECT_EQ(f[3].afterLines, std::vector<int>{4});
    EXPECT_EQ(f[3].sourceLine, 4);
}

TEST(ScriptRunner, HoldIsPressedOnceThenHeldThenReleased) {
    const auto f = RunScript("hold SHIFT 4\nwait 1\n");
    ASSERT_EQ(f.size(), 5u);
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::SHIFT));
    for (int i = 1; i < 4; ++i) {
        EXPECT_TRUE(Held(f[i], KeyboardKeys::SHIFT)) << i;
    }
    EXPECT_FALSE(Down(f[4], KeyboardKeys::SHIFT));
}

TEST(ScriptRunner, ClickIsDownForOneFrameAtItsPosition) {
    // The held-button case (ButtonPressed on the first frame only) is Mouse's, in MouseTests.
    const auto f = RunScript("click LEFT 10 20\nwait 3\n");
    ASSERT_EQ(f.size(), 4u);
    EXPECT_TRUE(Clicked(f[0]));
    EXPECT_EQ(f[0].input.mouse.GetAbsolutePosition(), Vector2(10, 20));
    for (int i = 1; i < 4; ++i) {
        EXPECT_FALSE(f[i].input.mouse.ButtonDown(MouseButtons::LEFT)) << i;
        EXPECT_FALSE(Clicked(f[i])) << i;
    }
}

TEST(ScriptRunner, BackToBackClicksGetAnUpFrameBetween) {
    // down at (10,10); up, pointer already at (20,20); down at (20,20).
    const auto f = RunScript("click LEFT 10 10\nclick LEFT 20 20\nexpect selected b\n");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_TRUE(Clicked(f[0]));
    EXPECT_FALSE(f[1].input.mouse.ButtonDown(MouseButtons::LEFT));
    EXPECT_EQ(f[1].input.mouse.GetAbsolutePosition(), Vector2(20, 20));
    EXPECT_TRUE(Clicked(f[2]));
    EXPECT_EQ(f[2].input.mouse.GetAbsolutePosition(), Vector2(20, 20));
    EXPECT_TRUE(f[1].afterLines.empty());
    EXPECT_EQ(f[2].afterLines, std::vector<int>{3});
}

TEST(ScriptRunner, BackToBackTapsArePressedTwice) {
    const auto f = RunScript("tap Q\ntap Q\n");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::Q));
    EXPECT_FALSE(Down(f[1], KeyboardKeys::Q));
    EXPECT_TRUE(Pressed(f[2], KeyboardKeys::Q));
}

TEST(ScriptRunner, TapOfAPressedKeyReleasesItFirstAndAfter) {
    const auto f = RunScript("press Q\nwait 1\ntap Q\nwait 1\n");
    ASSERT_EQ(f.size(), 4u);
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::Q));
    EXPECT_FALSE(Down(f[1], KeyboardKeys::Q));
    EXPECT_TRUE(Pressed(f[2], KeyboardKeys::Q));
    EXPECT_FALSE(Down(f[3], KeyboardKeys::Q));
}

TEST(ScriptRunner, DifferentTapsNeedNoGap) {
    const auto f = RunScript("tap Q\ntap L\n");
    ASSERT_EQ(f.size(), 2u);
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::Q));
    EXPECT_TRUE(Pressed(f[1], KeyboardKeys::L));
    EXPECT_FALSE(Down(f[1], KeyboardKeys::Q));
}

TEST(ScriptRunner, MoveIsRelativeMotionForOneFrame) {
    // 800x600 window, pointer starts at the centre (400, 300).
    const auto f = RunScript("window 800 600\nmove 100 -50\nwait 1\nmove 1000 0\n");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].input.mouse.GetAbsolutePosition(), Vector2(500, 250));
    EXPECT_NEAR(f[0].input.mouse.GetRelativePosition().x, 100 * Mouse::DefaultSensitivity, 1e-5f);
    EXPECT_NEAR(f[0].input.mouse.GetRelativePosition().y, -50 * Mouse::DefaultSensitivity, 1e-5f);
    EXPECT_EQ(f[1].input.mouse.GetRelativePosition(), Vector2());
    EXPECT_EQ(f[1].input.mouse.GetAbsolutePosition(), Vector2(500, 250));
    EXPECT_EQ(f[2].input.mouse.GetAbsolutePosition(), Vector2(800, 250));   // clamped to the window
}

TEST(ScriptRunner, MouseWarpIsNotMotion) {
    const auto f = RunScript("window 800 600\nmouse 10 20\nwait 1\n");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].input.mouse.GetAbsolutePosition(), Vector2(10, 20));
    EXPECT_EQ(f[0].input.mouse.GetRelativePosition(), Vector2());
}

TEST(ScriptRunner, PointerStartsAtTheWindowCentre) {
    const auto f = RunScript("window 640 480\nwait 1\n");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].input.mouse.GetAbsolutePosition(), Vector2(320, 240));
}

TEST(ScriptRunner, WheelMovesForOneFrame) {
    const auto f = RunScript("wheel 3\nwait 1\n");
    ASSERT_EQ(f.size(), 2u);
    EXPECT_TRUE(f[0].input.mouse.WheelMoved());
    EXPECT_EQ(f[0].input.mouse.GetWheelMovement(), 3);
    EXPECT_FALSE(f[1].input.mouse.WheelMoved());
}

TEST(ScriptRunner, WindowAndCameraComeBeforeTheirFrame) {
    const auto f = RunScript("window 800 600\ncamera 0 10 0 -10 90\nwait 2\n");
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].before, (std::vector<std::string_view>{"window", "camera"}));
    EXPECT_TRUE(f[1].before.empty());
}

TEST(ScriptRunner, ObserversRunAfterTheLatestFrame) {
    const auto f = RunScript("click LEFT 5 5\nexpect selected a\nscreenshot a.png\nwait 3\npickmap b.png\n");
    ASSERT_EQ(f.size(), 4u);
    EXPECT_EQ(f[0].afterLines, (std::vector<int>{2, 3}));   // the click frame itself
    EXPECT_TRUE(f[1].afterLines.empty());
    EXPECT_TRUE(f[2].afterLines.empty());
    EXPECT_EQ(f[3].afterLines, std::vector<int>{5});         // the last frame of the wait
}

TEST(ScriptRunner, ObserverAfterAStateChangeGetsAFrameShowingIt) {
    // camera then screenshot: one frame runs with the new camera, then the capture.
    const auto f = RunScript("wait 1\ncamera 0 0 0 0 0\nscreenshot a.png\n");
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[1].before, std::vector<std::string_view>{"camera"});
    EXPECT_EQ(f[1].afterLines, std::vector<int>{3});
}

TEST(ScriptRunner, ObserverBeforeAnyFrameGetsOne) {
    const auto f = RunScript("window 800 600\nscreenshot scene.png\n");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].before, std::vector<std::string_view>{"window"});
    EXPECT_EQ(f[0].afterLines, std::vector<int>{2});
}

TEST(ScriptRunner, TrailingStateChangeGetsAFinalFrame) {
    const auto f = RunScript("wait 1\npress SPACE\n");
    ASSERT_EQ(f.size(), 2u);
    EXPECT_TRUE(Pressed(f[1], KeyboardKeys::SPACE));
    EXPECT_EQ(f[1].sourceLine, 0);
}

TEST(ScriptRunner, WindowAloneRunsNoFrames) {
    EXPECT_TRUE(RunScript("window 800 600\n").empty());
}

TEST(ScriptRunner, CommentsAndBlankLinesTakeNoFrames) {
    const auto f = RunScript("# start\n\ntap Q # select mode\n\n# done\n");
    EXPECT_EQ(f.size(), 1u);
}

TEST(ScriptRunner, ModifierHeldDuringOtherKeys) {
    const auto f = RunScript("press SHIFT\ntap W\ntap W\nrelease SHIFT\nwait 1\n");
    ASSERT_EQ(f.size(), 4u);   // W, up (gap), W, then the release shown by wait
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::SHIFT));
    EXPECT_TRUE(Pressed(f[0], KeyboardKeys::W));
    EXPECT_TRUE(Held(f[1], KeyboardKeys::SHIFT));
    EXPECT_TRUE(Held(f[2], KeyboardKeys::SHIFT));
    EXPECT_TRUE(Pressed(f[2], KeyboardKeys::W));
    EXPECT_FALSE(Down(f[3], KeyboardKeys::SHIFT));
}

TEST(ScriptRunner, NextFrameAfterTheEndLeavesOutputsAlone) {
    ScriptRunner runner(Parse("tap Q\n"));
    InputState input;
    ScriptFrame frame;
    ASSERT_TRUE(runner.NextFrame(input, frame));
    frame.dt = 99.0f;
    EXPECT_FALSE(runner.NextFrame(input, frame));
    EXPECT_EQ(frame.dt, 99.0f);
    EXPECT_EQ(runner.FramesRun(), 1);
    EXPECT_TRUE(input.keyboard.KeyPressed(KeyboardKeys::Q));
}

TEST(ScriptRunner, LongWaitsAreCountedWithoutRunningThem) {
    ScriptRunner runner(Parse("wait 10000000\n"));
    EXPECT_EQ(runner.TotalFrames(), 10'000'000);
    EXPECT_FALSE(runner.Finished());
}

TEST(ScriptRunner, AClickEveryFrameForAHundredThousandFrames) {
    std::string text;
    for (int i = 0; i < 50'000; ++i) {
        text += "click LEFT " + std::to_string(i % 800) + " 100\n";
    }
    ScriptRunner runner(Parse(text));
    EXPECT_EQ(runner.TotalFrames(), 99'999);   // 50 000 down frames and the 49 999 gaps between
    InputState input;
    ScriptFrame frame;
    std::int64_t presses = 0;
    while (runner.NextFrame(input, frame)) {
        presses += input.mouse.ButtonPressed(MouseButtons::LEFT) ? 1 : 0;
    }
    EXPECT_EQ(presses, 50'000);
}
