// The encoder alone (Plugins/Video): synthetic frames encoded and decoded back with FFmpeg.
#include "VideoDecode.h"
#include "VideoEncoder.h"
#include "VideoFormat.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace VideoEncoderTests {
    using namespace NCL::Rendering;

    // A frame with a gradient and a square that moves with the frame number: smooth areas and
    // edges, as a rendered scene has.
    Image Frame(int width, int height, int n) {
        Image image(width, height);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                std::uint8_t* p = image.Pixel(x, y);
                const bool square = x >= 10 + 3 * n && x < 40 + 3 * n && y >= 20 && y < 50;
                p[0] = static_cast<std::uint8_t>(square ? 240 : x * 255 / width);
                p[1] = static_cast<std::uint8_t>(square ? 40 : y * 255 / height);
                p[2] = static_cast<std::uint8_t>(square ? 30 : 128);
                p[3] = 255;
            }
        }
        return image;
    }

    fs::path Scratch(const std::string& name) {
        const fs::path dir = fs::temp_directory_path() / ("ncl-video-" + std::to_string(::getpid()) + "-" + name);
        fs::remove_all(dir);
        return dir;
    }

    struct Encoded {
        Status status;
        bool existedBeforeCommit = true;
    };

    Encoded Encode(const fs::path& dir, const std::string& name, int width, int height, int frames, int fps = 60) {
        Encoded e;
        std::unique_ptr<OutputFolder> out;
        e.status = OutputFolder::Open(dir, true, out);
        if (!e.status) return e;
        PendingFile file;
        e.status = out->BeginFile(name, file);
        if (!e.status) return e;
        std::unique_ptr<VideoEncoder> video;
        VideoEncoder::Failure failure;
        VideoSettings settings;
        settings.width = width;
        settings.height = height;
        settings.fps = fps;
        e.status = VideoEncoder::Open(file, *VideoFormatFor(name), settings, video, failure);
        if (!e.status) return e;
        for (int n = 0; n < frames && e.status; ++n) {
            e.status = video->AddFrame(Frame(width, height, n));
        }
        if (e.status) e.status = video->Finish();
        e.existedBeforeCommit = fs::exists(dir / name);
        if (e.status) e.status = file.Commit();
        return e;
    }

    class EveryFormat : public ::testing::TestWithParam<const char*> {};

    TEST_P(EveryFormat, FramesComeBackInOrderAtTheirSize) {
        const std::string name = std::string("clip") + GetParam();
        const fs::path dir = Scratch(std::string("fmt") + GetParam());
        const Encoded e = Encode(dir, name, 128, 96, 12, 30);
        ASSERT_TRUE(e.status) << e.status.Message();
        EXPECT_FALSE(e.existedBeforeCommit) << "the name appeared before the file was whole";
        const VideoDecode::Decoded d = VideoDecode::DecodeVideo((dir / name).string());
        ASSERT_TRUE(d.error.empty()) << d.error;
        EXPECT_EQ(d.width, 128);
        EXPECT_EQ(d.height, 96);
        ASSERT_EQ(d.frames.size(), 12u);
        // This frame is harsh on purpose: a saturated square's sharp chroma edges are what 4:2:0
        // subsampling loses most (measured 33-35 dB at CRF 12 / VP9 CRF 30), so the floor here
        // is 30 dB; the demo's rendered frames are held to 35 dB (VideoDemoTests). GIF is 8-bit
        // RGB 3-3-2 with dithering, measured 19.5 dB here: its floor is 18 dB.
        const double floor = std::string(GetParam()) == ".gif" ? 18.0 : 30.0;
        for (int n = 0; n < 12; ++n) {
            const double psnr = VideoDecode::Psnr(d.frames[static_cast<std::size_t>(n)], Frame(128, 96, n));
            EXPECT_GE(psnr, floor) << name << " frame " << n;
            // Frame n matches frame n better than its neighbour: the order is kept.
            if (n + 1 < 12) {
                EXPECT_GT(psnr, VideoDecode::Psnr(d.frames[static_cast<std::size_t>(n)], Frame(128, 96, n + 1)));
            }
        }
        fs::remove_all(dir);
    }
    INSTANTIATE_TEST_SUITE_P(Video, EveryFormat, ::testing::Values(".mp4", ".webm", ".gif"),
                             [](const auto& info) { return std::string(info.param + 1); });

    TEST(VideoEncoder, FrameOfAnotherSizeIsRefused) {
        const fs::path dir = Scratch("size");
        std::unique_ptr<OutputFolder> out;
        ASSERT_TRUE(OutputFolder::Open(dir, true, out));
        PendingFile file;
        ASSERT_TRUE(out->BeginFile("a.mp4", file));
        std::unique_ptr<VideoEncoder> video;
        VideoEncoder::Failure failure;
        ASSERT_TRUE(VideoEncoder::Open(file, *VideoFormatFor("a.mp4"), {64, 48, 60, ""}, video, failure));
        const Status s = video->AddFrame(Frame(32, 48, 0));
        EXPECT_FALSE(s);
        EXPECT_NE(s.Message().find("frame is 32x48, the video 64x48"), std::string::npos) << s.Message();
        file.Discard();
        video.reset();
        out.reset();
        EXPECT_TRUE(fs::is_empty(dir)) << "a discarded video left a file";
        fs::remove_all(dir);
    }

    TEST(VideoEncoder, UnknownEncoderIsAnEnvironmentFailure) {
        const fs::path dir = Scratch("noenc");
        std::unique_ptr<OutputFolder> out;
        ASSERT_TRUE(OutputFolder::Open(dir, true, out));
        PendingFile file;
        ASSERT_TRUE(out->BeginFile("a.mp4", file));
        std::unique_ptr<VideoEncoder> video;
        VideoEncoder::Failure failure = VideoEncoder::Failure::None;
        const Status s = VideoEncoder::Open(file, *VideoFormatFor("a.mp4"), {64, 48, 60, "no-such-encoder"}, video, failure);
        EXPECT_FALSE(s);
        EXPECT_EQ(failure, VideoEncoder::Failure::NoEncoder);
        EXPECT_NE(s.Message().find("FFmpeg has no video encoder 'no-such-encoder' for H.264"), std::string::npos)
            << s.Message();
        EXPECT_EQ(video, nullptr);
        fs::remove_all(dir);
    }

    TEST(VideoFormat, ByExtensionAndLimits) {
        EXPECT_STREQ(VideoFormatFor("a/b.mp4")->codec, "H.264");
        EXPECT_STREQ(VideoFormatFor("b.webm")->codec, "VP9");
        EXPECT_STREQ(VideoFormatFor("b.gif")->codec, "GIF");
        EXPECT_EQ(VideoFormatFor("b.avi"), nullptr);
        EXPECT_EQ(VideoFormatFor(".mp4"), nullptr);
        EXPECT_EQ(VideoFormatFor("b.MP4"), nullptr);
        const VideoFormat& mp4 = *VideoFormatFor("a.mp4");
        EXPECT_EQ(CheckVideoSize(mp4, 1280, 720), "");
        EXPECT_EQ(CheckVideoSize(mp4, 8192, 4320), "");
        EXPECT_NE(CheckVideoSize(mp4, 8192, 4322).find("too large"), std::string::npos);
        EXPECT_NE(CheckVideoSize(mp4, 16384, 16384).find("too large"), std::string::npos);
        EXPECT_NE(CheckVideoSize(mp4, 641, 360).find("even width and height"), std::string::npos);
        EXPECT_EQ(CheckVideoSize(*VideoFormatFor("a.gif"), 641, 361), "");
    }
}  // namespace VideoEncoderTests
