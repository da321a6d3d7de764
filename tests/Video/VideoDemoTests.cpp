// The demo's --video: tests/report/report-run.txt (640x360, 8 frames) encoded, decoded back.
#include "ImageReader.h"
#include "VideoDecode.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#ifdef NCL_DEMO_EXE
namespace fs = std::filesystem;

namespace VideoDemoTests {
    using namespace NCL::Rendering;

    // The frames of report-run.txt, counted from 1 (ScriptRunner.h's rules): `wait 1` is frame 1
    // (01-scene.png); `tap Q` frame 2; the first click frame 3 (02-cube-selected.png); the second
    // click needs the button up first, frame 4, and is down in frame 5 (03-sphere-selected.png);
    // `wait 3` frames 6-8. Eight frames.
    constexpr int RunFrames = 8;
    const std::pair<const char*, int> Screenshots[] = {
        {"01-scene.png", 1}, {"02-cube-selected.png", 3}, {"03-sphere-selected.png", 5}};

    // Frame `frame` (from 1) of a decoded video.
    const auto& Frame(const VideoDecode::Decoded& d, int frame) { return d.frames.at(static_cast<std::size_t>(frame - 1)); }

    // Runs the demo; returns its exit status.
    int RunDemo(const fs::path& out, const std::string& extraArgs) {
        const std::string command = std::string("'") + NCL_DEMO_EXE + "' '" + NCL_SOURCE_DIR +
                                    "/tests/report/report-run.txt' --out '" + out.string() + "' " + extraArgs +
                                    " >'" + out.string() + ".log' 2>&1";
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    class DemoVideo : public ::testing::TestWithParam<const char*> {};

    TEST_P(DemoVideo, EveryFrameAtTheWindowSizeMatchingTheScreenshots) {
        const std::string ext = GetParam();
        const fs::path out = fs::path(NCL_TEST_OUTPUT_DIR) / ("demo-video" + ext.substr(1));
        fs::remove_all(out);
        ASSERT_EQ(RunDemo(out, "--video run" + ext + " --video-pace real"), 1) << "see " << out.string() << ".log (two expects fail on purpose)";
        const VideoDecode::Decoded d = VideoDecode::DecodeVideo((out / ("run" + ext)).string());
        ASSERT_TRUE(d.error.empty()) << d.error;
        EXPECT_EQ(d.width, 640);
        EXPECT_EQ(d.height, 360);
        ASSERT_EQ(static_cast<int>(d.frames.size()), RunFrames);
        if (ext != ".gif") {
            // WebM (Matroska) keeps timestamps in milliseconds: 16 or 17 ms a frame reads as 59.94.
            EXPECT_NEAR(d.fps, 60.0, ext == ".webm" ? 0.1 : 0.01);
        }
        // H.264 (CRF 12) and VP9 (CRF 30) in yuv420p: 35 dB, the bound (measured 36.9-38.8
        // and 35.8-38.0 dB on llvmpipe). GIF's fixed 3-3-2 palette with dithering measures 21.3 dB:
        // its floor is 20 dB, a check that the frame is the right one, not a quality bound.
        const double floor = ext == ".gif" ? 20.0 : 35.0;
        for (const auto& [name, frame] : Screenshots) {
            Image shot;
            ASSERT_TRUE(ReadImage(out / name, shot));
            const double psnr = VideoDecode::Psnr(Frame(d, frame), shot);
            std::printf("%s: frame %d against %s: PSNR %.2f dB\n", ext.c_str(), frame, name, psnr);
            EXPECT_GE(psnr, floor) << name << " against video frame " << frame;
        }
        // The cube turns green in frame 3: frame 2 must not pass for it (the comparison can fail).
        Image selected;
        ASSERT_TRUE(ReadImage(out / "02-cube-selected.png", selected));
        EXPECT_LT(VideoDecode::Psnr(Frame(d, 2), selected), VideoDecode::Psnr(Frame(d, 3), selected));
    }
    INSTANTIATE_TEST_SUITE_P(Video, DemoVideo, ::testing::Values(".mp4", ".webm", ".gif"),
                             [](const auto& info) { return std::string(info.param + 1); });

    TEST(DemoVideo, VideoFpsSetsTheRate) {
        const fs::path out = fs::path(NCL_TEST_OUTPUT_DIR) / "demo-video-fps";
        fs::remove_all(out);
        ASSERT_EQ(RunDemo(out, "--video run.mp4 --video-fps 24 --video-pace real"), 1);
        const VideoDecode::Decoded d = VideoDecode::DecodeVideo((out / "run.mp4").string());
        ASSERT_TRUE(d.error.empty()) << d.error;
        EXPECT_NEAR(d.fps, 24.0, 0.01);
        EXPECT_EQ(static_cast<int>(d.frames.size()), RunFrames);
    }

    class DemoVideoHold : public ::testing::TestWithParam<const char*> {};

    TEST_P(DemoVideoHold, ShortScript_HoldsEachScreenshotASecond) {
        // report-run.txt is 8 frames (0.13 s): --video-pace auto holds. Screenshots in frames 1, 3
        // and 5 (3 and 5 also clicks) last 60 periods of 1/60 s, the others one: frame starts
        // 0, 60, 61, 121, 122, 182, 183, 184 periods. Matroska keeps milliseconds: 1 ms allowed.
        const std::string ext = GetParam();
        const fs::path out = fs::path(NCL_TEST_OUTPUT_DIR) / ("demo-video-hold" + ext.substr(1));
        fs::remove_all(out);
        ASSERT_EQ(RunDemo(out, "--video run" + ext), 1) << "see " << out.string() << ".log";
        const VideoDecode::Decoded d = VideoDecode::DecodeVideo((out / ("run" + ext)).string());
        ASSERT_TRUE(d.error.empty()) << d.error;
        ASSERT_EQ(static_cast<int>(d.frames.size()), RunFrames);
        const int starts[RunFrames] = {0, 60, 61, 121, 122, 182, 183, 184};
        for (int i = 0; i < RunFrames; ++i) {
            EXPECT_NEAR(d.seconds[static_cast<std::size_t>(i)], starts[i] / 60.0, 0.0011) << "frame " << i + 1;
        }
        // The held frames are still the screenshots.
        for (const auto& [name, frame] : Screenshots) {
            Image shot;
            ASSERT_TRUE(ReadImage(out / name, shot));
            EXPECT_GE(VideoDecode::Psnr(Frame(d, frame), shot), 35.0) << name;
        }
    }
    INSTANTIATE_TEST_SUITE_P(Video, DemoVideoHold, ::testing::Values(".mp4", ".webm"),
                             [](const auto& info) { return std::string(info.param + 1); });
    #endif
}  // namespace VideoDemoTests
