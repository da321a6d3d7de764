// The parser: what each command parses to, and the exact text of each error message.
#include "ScriptParser.h"

#include <gtest/gtest.h>

#include <string>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace ScriptParserTests {
    // The one error a script gives, as printed; "" when it parses.
    std::string Error(std::string_view text) {
        const ScriptParseResult r = ParseScript(text, "demo.txt");
        if (r.Ok()) {
            return "";
        }
        return r.errors.front().ToString();
    }

    // The script's only command; fails the test when it does not parse to exactly one.
    ScriptCommand Only(std::string_view text) {
        const ScriptParseResult r = ParseScript(text, "demo.txt");
        EXPECT_TRUE(r.Ok()) << r.ErrorText();
        EXPECT_EQ(r.script.commands.size(), 1u);
        return r.script.commands.empty() ? ScriptCommand{} : r.script.commands.front();
    }

    // The command as alternative T; a default T (and a failure) when it is another.
    template <class T>
    T As(const ScriptCommand& c) {
        const T* command = std::get_if<T>(&c);
        EXPECT_NE(command, nullptr) << "a '" << ScriptCommandName(c) << "' command, expected '" << T::keyword << "'";
        return command ? *command : T{};
    }
}

using ScriptParserTests::Error;
using ScriptParserTests::Only;
using ScriptParserTests::As;

// --- commands as parsed ---

TEST(ScriptParser, EveryCommandParses) {
    const ScriptParseResult r = ParseScript(
        "window 800 600\n"
        "camera -60 40 60 -15 315\n"
        "mouse 400 300\n"
        "move 10 -5\n"
        "press W\n"
        "release W\n"
        "tap Q\n"
        "hold SHIFT 30\n"
        "click LEFT\n"
        "click RIGHT 100 200\n"
        "wheel -2\n"
        "wait 60\n"
        "screenshot scene.png\n"
        "pickmap shots/ids.png\n"
        "expect selected cube_3\n"
        "expect hit none\n"
        "expect distance 12.5 0.01\n",
        "demo.txt");
    ASSERT_TRUE(r.Ok()) << r.ErrorText();
    const auto& c = r.script.commands;
    ASSERT_EQ(c.size(), 17u);
    EXPECT_EQ(r.script.windowWidth, 800);
    EXPECT_EQ(r.script.windowHeight, 600);
    EXPECT_TRUE(r.script.windowFromScript);
    EXPECT_EQ(As<Commands::Window>(c[0]).width, 800);
    EXPECT_EQ(As<Commands::Window>(c[0]).height, 600);
    EXPECT_EQ(As<Commands::Camera>(c[1]).position, Maths::Vector3(-60, 40, 60));
    EXPECT_EQ(As<Commands::Camera>(c[1]).pitch, -15.0f);
    EXPECT_EQ(As<Commands::Camera>(c[1]).yaw, 315.0f);
    EXPECT_EQ(As<Commands::Mouse>(c[2]).pixel, Maths::Vector2(400, 300));
    EXPECT_EQ(As<Commands::Move>(c[3]).motion, Maths::Vector2(10, -5));
    EXPECT_EQ(As<Commands::Press>(c[4]).key, KeyboardKeys::W);
    EXPECT_EQ(As<Commands::Release>(c[5]).key, KeyboardKeys::W);
    EXPECT_EQ(As<Commands::Tap>(c[6]).key, KeyboardKeys::Q);
    EXPECT_EQ(As<Commands::Hold>(c[7]).key, KeyboardKeys::SHIFT);
    EXPECT_EQ(As<Commands::Hold>(c[7]).frames, 30);
    EXPECT_EQ(As<Commands::Click>(c[8]).button, MouseButtons::LEFT);
    EXPECT_FALSE(As<Commands::Click>(c[8]).pixel.has_value());
    EXPECT_EQ(As<Commands::Click>(c[9]).button, MouseButtons::RIGHT);
    EXPECT_EQ(As<Commands::Click>(c[9]).pixel, Maths::Vector2(100, 200));
    EXPECT_EQ(As<Commands::Wheel>(c[10]).notches, -2);
    EXPECT_EQ(As<Commands::Wait>(c[11]).frames, 60);
    EXPECT_EQ(As<Commands::Screenshot>(c[12]).file, "scene.png");
    EXPECT_EQ(As<Commands::Pickmap>(c[13]).file, "shots/ids.png");
    EXPECT_EQ(As<Commands::ExpectSelected>(c[14]).object, "cube_3");
    EXPECT_EQ(As<Commands::ExpectHit>(c[15]).object, "");
    EXPECT_EQ(As<Commands::ExpectDistance>(c[16]).distance, 12.5f);
    EXPECT_EQ(As<Commands::ExpectDistance>(c[16]).tolerance, 0.01f);
    EXPECT_EQ(PlaceOf(c[16]).line, 17);
    EXPECT_EQ(PlaceOf(c[16]).column, 1);
}

TEST(ScriptParser, CommentsBlankLinesCaseAndCrlfAreTolerated) {
    const ScriptParseResult r = ParseScript(
        "# a demo\r\n"
        "\r\n"
        "   \t\n"
        "  TAP q   # toggle select mode\r\n"
        "Click left 5 5\n"
        "EXPECT SELECTED None",
        "demo.txt");
    ASSERT_TRUE(r.Ok()) << r.ErrorText();
    ASSERT_EQ(r.script.commands.size(), 3u);
    EXPECT_EQ(As<Commands::Tap>(r.script.commands[0]).key, KeyboardKeys::Q);
    EXPECT_EQ(PlaceOf(r.script.commands[0]).line, 4);
    EXPECT_EQ(PlaceOf(r.script.commands[0]).column, 3);
    EXPECT_EQ(As<Commands::Click>(r.script.commands[1]).button, MouseButtons::LEFT);
    EXPECT_EQ(As<Commands::ExpectSelected>(r.script.commands[2]).object, "");   // "None" is nothing, in any case
}

TEST(ScriptParser, ObjectNamesKeepTheirCase) {
    EXPECT_EQ(As<Commands::ExpectSelected>(Only("expect selected Cube_03")).object, "Cube_03");
}

TEST(ScriptParser, WindowDefaultsToTheOptionsSize) {
    ScriptParseOptions options;
    options.defaultWindowWidth = 640;
    options.defaultWindowHeight = 480;
    const ScriptParseResult r = ParseScript("wait 1\n", "demo.txt", options);
    ASSERT_TRUE(r.Ok());
    EXPECT_EQ(r.script.windowWidth, 640);
    EXPECT_EQ(r.script.windowHeight, 480);
    EXPECT_FALSE(r.script.windowFromScript);
    EXPECT_EQ(ParseScript("mouse 700 10\n", "demo.txt", options).errors.front().ToString(),
              "demo.txt:1:7: mouse position (700, 10) is outside the 640x480 window");
}

TEST(ScriptParser, MouseOnTheWindowEdgeIsInside) {
    EXPECT_EQ(Error("window 800 600\nmouse 800 600\nmouse 0 0\n"), "");
}

TEST(ScriptParser, SubfolderOutputNamesAreAccepted) {
    EXPECT_EQ(As<Commands::Screenshot>(Only("screenshot a/b/c.png")).file, "a/b/c.png");
}

// --- errors: commands and names ---

TEST(ScriptParserErrors, UnknownCommandSuggestsTheNearest) {
    EXPECT_EQ(Error("wait 1\nwait 1\nwait 1\nwait 1\nwait 1\nwait 1\nwait 1\nwait 1\nwait 1\nwait 1\nwait 1\n"
                    "      clik LEFT\n"),
              "demo.txt:12:7: unknown command 'clik' (did you mean 'click'?)");
    EXPECT_EQ(Error("screnshot a.png"), "demo.txt:1:1: unknown command 'screnshot' (did you mean 'screenshot'?)");
}

TEST(ScriptParserErrors, UnknownCommandFarFromAnyHasNoSuggestion) {
    EXPECT_EQ(Error("xyzzy 1 2"), "demo.txt:1:1: unknown command 'xyzzy'");
}

TEST(ScriptParserErrors, UnknownKeySuggestsTheNearest) {
    EXPECT_EQ(Error("press SHFT"), "demo.txt:1:7: unknown key 'SHFT' (did you mean 'SHIFT'?)");
    EXPECT_EQ(Error("tap F13"), "demo.txt:1:5: unknown key 'F13' (did you mean 'F1'?)");
    EXPECT_EQ(Error("hold 7 10"), "demo.txt:1:6: unknown key '7'");
}

TEST(ScriptParserErrors, UnknownButtonSuggestsTheNearest) {
    EXPECT_EQ(Error("click LFT"), "demo.txt:1:7: unknown mouse button 'LFT' (did you mean 'LEFT'?)");
}

TEST(ScriptParserErrors, UnknownExpectation) {
    EXPECT_EQ(Error("expect selectd cube"), "demo.txt:1:8: unknown expectation 'selectd' (did you mean 'selected'?)");
    EXPECT_EQ(Error("expect"), "demo.txt:1:1: 'expect' needs what to check: selected, hit, distance, sees, image or pick");
    EXPECT_EQ(Error("expect imag a.png"), "demo.txt:1:8: unknown expectation 'imag' (did you mean 'image'?)");
}

TEST(ScriptParser, PictureAndSightExpectations) {
    // The default window is 1280x720: pick pixels are 0..1279 and 0..719.
    const ScriptParseResult r = ParseScript(
        "expect sees cube-0-1\nexpect sees none\nexpect pick 1279 719 floor\nexpect pick 0 0 none\n"
        "expect image ../golden/a.png\nexpect image a.png 0.25\n",
        "demo.txt");
    ASSERT_TRUE(r.Ok()) << r.ErrorText();
    ASSERT_EQ(r.script.commands.size(), 6u);
    const auto& c = r.script.commands;
    EXPECT_EQ(As<Commands::ExpectSees>(c[0]).object, "cube-0-1");
    EXPECT_EQ(As<Commands::ExpectSees>(c[1]).object, "");
    EXPECT_EQ(As<Commands::ExpectPick>(c[2]).x, 1279);
    EXPECT_EQ(As<Commands::ExpectPick>(c[2]).y, 719);
    EXPECT_EQ(As<Commands::ExpectPick>(c[2]).object, "floor");
    EXPECT_EQ(As<Commands::ExpectPick>(c[3]).object, "");
    EXPECT_EQ(As<Commands::ExpectImage>(c[4]).golden, "../golden/a.png");
    EXPECT_FALSE(As<Commands::ExpectImage>(c[4]).tolerance.has_value());
    EXPECT_EQ(As<Commands::ExpectImage>(c[5]).tolerance, 0.25f);
}

TEST(ScriptParserErrors, PictureExpectations) {
    EXPECT_EQ(Error("expect pick 1280 0 floor"), "demo.txt:1:13: pick x '1280' is out of range (0 to 1279)");
    EXPECT_EQ(Error("expect pick 0 0"), "demo.txt:1:1: 'expect pick' takes 3 arguments (X Y NAME or none), got 2");
    EXPECT_EQ(Error("expect image a.jpg"), "demo.txt:1:14: golden 'a.jpg' must be a .png file");
    EXPECT_EQ(Error("expect image a.png 1.5"), "demo.txt:1:20: tolerance '1.5' must be a fraction from 0 to 1");
    EXPECT_EQ(Error("expect image"), "demo.txt:1:1: 'expect image' takes 1 argument (GOLDEN.png [TOLERANCE]), got 0");
    EXPECT_EQ(Error("expect sees"), "demo.txt:1:1: 'expect sees' takes 1 argument (NAME or none), got 0");
}

// --- errors: argument counts ---

TEST(ScriptParserErrors, TooFewArgumentsPointAtTheCommand) {
    EXPECT_EQ(Error("  mouse 10"), "demo.txt:1:3: 'mouse' takes 2 arguments (X Y), got 1");
    EXPECT_EQ(Error("camera 1 2 3"), "demo.txt:1:1: 'camera' takes 5 arguments (X Y Z PITCH YAW), got 3");
    EXPECT_EQ(Error("tap"), "demo.txt:1:1: 'tap' takes 1 argument (KEY), got 0");
    EXPECT_EQ(Error("expect selected"), "demo.txt:1:1: 'expect selected' takes 1 argument (NAME or none), got 0");
    EXPECT_EQ(Error("expect distance 3"), "demo.txt:1:1: 'expect distance' takes 2 arguments (D TOLERANCE), got 1");
}

TEST(ScriptParserErrors, TooManyArgumentsPointAtTheFirstExtra) {
    EXPECT_EQ(Error("wait 1 2"), "demo.txt:1:8: 'wait' takes 1 argument (FRAMES), got 2");
    EXPECT_EQ(Error("window 1 2 3"), "demo.txt:1:12: 'window' takes 2 arguments (W H), got 3");
    EXPECT_EQ(Error("screenshot a.png b.png"), "demo.txt:1:18: 'screenshot' takes 1 argument (NAME.png), got 2");
}

TEST(ScriptParserErrors, ClickTakesOneOrThreeArguments) {
    EXPECT_EQ(Error("click LEFT 10"), "demo.txt:1:12: 'click' takes 1 or 3 arguments (BUTTON [X Y]), got 2");
    EXPECT_EQ(Error("click"), "demo.txt:1:1: 'click' takes 1 or 3 arguments (BUTTON [X Y]), got 0");
    EXPECT_EQ(Error("click LEFT 1 2 3"), "demo.txt:1:16: 'click' takes 1 or 3 arguments (BUTTON [X Y]), got 4");
}

// --- errors: numbers ---

TEST(ScriptParserErrors, NonNumbers) {
    EXPECT_EQ(Error("mouse 12abc 5"), "demo.txt:1:7: mouse x '12abc' is not a number");
    EXPECT_EQ(Error("camera 0 0 0 0 east"), "demo.txt:1:16: camera yaw 'east' is not a number");
    EXPECT_EQ(Error("move 1 0x10"), "demo.txt:1:8: move dy '0x10' is not a number");
}

TEST(ScriptParserErrors, NanAndInfinities) {
    EXPECT_EQ(Error("camera nan 0 0 0 0"), "demo.txt:1:8: camera x 'nan' is not a finite number");
    EXPECT_EQ(Error("move inf 0"), "demo.txt:1:6: move dx 'inf' is not a finite number");
    EXPECT_EQ(Error("expect distance -Infinity 1"), "demo.txt:1:17: distance '-Infinity' is not a finite number");
}

TEST(ScriptParserErrors, BeyondFloatRange) {
    EXPECT_EQ(Error("camera 1e39 0 0 0 0"), "demo.txt:1:8: camera x '1e39' is beyond the range of a float");
    EXPECT_EQ(Error("move 0 -1e400"), "demo.txt:1:8: move dy '-1e400' is beyond the range of a float");
}

TEST(ScriptParserErrors, CameraPitchBeyondVertical) {
    EXPECT_EQ(Error("camera 0 0 0 95 0"), "demo.txt:1:14: camera pitch '95' is out of range (-90 to 90)");
}

TEST(ScriptParserErrors, FrameCounts) {
    EXPECT_EQ(Error("wait -5"), "demo.txt:1:6: frame count '-5' is out of range (1 to 10000000)");
    EXPECT_EQ(Error("wait 0"), "demo.txt:1:6: frame count '0' is out of range (1 to 10000000)");
    EXPECT_EQ(Error("wait 10000001"), "demo.txt:1:6: frame count '10000001' is out of range (1 to 10000000)");
    EXPECT_EQ(Error("wait 99999999999999999999"),
              "demo.txt:1:6: frame count '99999999999999999999' is out of range (1 to 10000000)");
    EXPECT_EQ(Error("hold Q 1.5"), "demo.txt:1:8: frame count '1.5' is not a whole number");
    EXPECT_EQ(Error("wait 12abc"), "demo.txt:1:6: frame count '12abc' is not a whole number");
    EXPECT_EQ(Error("wait nan"), "demo.txt:1:6: frame count 'nan' is not a whole number");
    EXPECT_EQ(Error("wait 10000000"), "");
}

TEST(ScriptParserErrors, TotalFramesAreCapped) {
    EXPECT_EQ(Error("wait 10000000\ntap Q\n"), "demo.txt:2:1: the script runs more than 10000000 frames in all");
    EXPECT_EQ(Error("hold Q 5000000\nwait 5000000\n"), "");
}

TEST(ScriptParserErrors, Wheel) {
    EXPECT_EQ(Error("wheel 0"), "demo.txt:1:7: wheel notches must not be 0");
    EXPECT_EQ(Error("wheel 1001"), "demo.txt:1:7: wheel notches '1001' is out of range (-1000 to 1000)");
    EXPECT_EQ(Error("wheel 1.5"), "demo.txt:1:7: wheel notches '1.5' is not a whole number");
}

TEST(ScriptParserErrors, ExpectDistanceMustNotBeNegative) {
    EXPECT_EQ(Error("expect distance -1 0.1"), "demo.txt:1:17: distance '-1' must not be negative");
    EXPECT_EQ(Error("expect distance 1 -0.1"), "demo.txt:1:19: tolerance '-0.1' must not be negative");
}

// --- errors: window ---

TEST(ScriptParserErrors, WindowSizeLimits) {
    EXPECT_EQ(Error("window 0 0"), "demo.txt:1:8: window width '0' is out of range (1 to 16384)");
    EXPECT_EQ(Error("window 100000 100000"), "demo.txt:1:8: window width '100000' is out of range (1 to 16384)");
    EXPECT_EQ(Error("window 800 16385"), "demo.txt:1:12: window height '16385' is out of range (1 to 16384)");
    EXPECT_EQ(Error("window 800.5 600"), "demo.txt:1:8: window width '800.5' is not a whole number");
    EXPECT_EQ(Error("window 1 1\nwait 1"), "");
    EXPECT_EQ(Error("window 16384 16384\nwait 1"), "");
}

TEST(ScriptParserErrors, WindowMustBeFirst) {
    EXPECT_EQ(Error("# comments first are fine\nwindow 800 600\nwait 1\n"), "");
    EXPECT_EQ(Error("wait 1\n  window 800 600\n"), "demo.txt:2:3: 'window' must be the first command in the script");
    EXPECT_EQ(Error("window 800 600\nwindow 640 480\n"), "demo.txt:2:1: 'window' must be the first command in the script");
}

TEST(ScriptParserErrors, MouseOutsideTheWindow) {
    EXPECT_EQ(Error("window 800 600\nmouse 801 10\n"), "demo.txt:2:7: mouse position (801, 10) is outside the 800x600 window");
    EXPECT_EQ(Error("window 800 600\nmouse -1 10\n"), "demo.txt:2:7: mouse position (-1, 10) is outside the 800x600 window");
    EXPECT_EQ(Error("window 800 600\nclick LEFT 10 600.5\n"),
              "demo.txt:2:12: click position (10, 600.5) is outside the 800x600 window");
}

// --- errors: output names ---

TEST(ScriptParserErrors, OutputNamesStayInsideTheOutputFolder) {
    EXPECT_EQ(Error("screenshot /tmp/a.png"), "demo.txt:1:12: screenshot name '/tmp/a.png' must be relative to the output folder");
    EXPECT_EQ(Error("screenshot ../a.png"), "demo.txt:1:12: screenshot name '../a.png' must not climb out of the output folder with '..'");
    EXPECT_EQ(Error("pickmap shots/../../a.png"), "demo.txt:1:9: pickmap name 'shots/../../a.png' must not climb out of the output folder with '..'");
    EXPECT_EQ(Error("screenshot a\\b.png"), "demo.txt:1:12: screenshot name 'a\\b.png' must not contain a backslash");
    EXPECT_EQ(Error("screenshot ./a.png"), "demo.txt:1:12: screenshot name './a.png' must not contain empty or '.' path components");
    EXPECT_EQ(Error("screenshot a//b.png"), "demo.txt:1:12: screenshot name 'a//b.png' must not contain empty or '.' path components");
    EXPECT_EQ(Error("screenshot a.jpg"), "demo.txt:1:12: screenshot name 'a.jpg' must end in .png");
    EXPECT_EQ(Error("screenshot a.PNG"), "demo.txt:1:12: screenshot name 'a.PNG' must end in .png");
    EXPECT_EQ(Error("screenshot .png"), "demo.txt:1:12: screenshot name '.png' needs a name before .png");
    EXPECT_EQ(Error("screenshot " + std::string(252, 'a') + ".png"),
              "demo.txt:1:12: screenshot name '" + std::string(40, 'a') + "...' is longer than 255 bytes");
    EXPECT_EQ(Error("screenshot ..png"), "");   // a dot in a name is not a '..' component
}

TEST(ScriptParserErrors, OutputNamesAreUsedOnce) {
    EXPECT_EQ(Error("screenshot a.png\nwait 1\npickmap a.png\n"), "demo.txt:3:9: pickmap name 'a.png' is already used on line 1");
}

TEST(ScriptParserErrors, EveryBadLineIsReportedAndNothingIsKept) {
    const ScriptParseResult r = ParseScript("clik LEFT\nwait 1\ntap SHFT\nwait -1\n", "demo.txt");
    ASSERT_EQ(r.errors.size(), 3u);
    EXPECT_EQ(r.ErrorText(),
              "demo.txt:1:1: unknown command 'clik' (did you mean 'click'?)\n"
              "demo.txt:3:5: unknown key 'SHFT' (did you mean 'SHIFT'?)\n"
              "demo.txt:4:6: frame count '-1' is out of range (1 to 10000000)\n");
    EXPECT_TRUE(r.script.commands.empty());
}
