// PNG output: exact round trips through stb_image for every filter, deterministic bytes, and the
// file written atomically.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "ImageReader.h"
#include "PNGWriter.h"
#include "ScratchDirectory.h"

namespace PNGWriterTests {
    using namespace NCL::Rendering;

    // 37x23 (odd sizes, so no filter sees a power-of-two row), every channel varying, alpha too.
    Image Pattern() {
        Image image(37, 23);
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x) {
                std::uint8_t* p = image.Pixel(x, y);
                p[0] = static_cast<std::uint8_t>(x * 7);
                p[1] = static_cast<std::uint8_t>(y * 11);
                p[2] = static_cast<std::uint8_t>((x * y) ^ 0x5A);
                p[3] = static_cast<std::uint8_t>(255 - x - y);
            }
        }
        return image;
    }

    TEST(PNGWriter, RoundTripIsExactForEveryFilterAndStrategy) {
        const Image original = PNGWriterTests::Pattern();
        for (int filter = -1; filter <= 4; ++filter) {
            for (int strategy : {0, 1, 2, 3, 4}) {
                std::vector<std::uint8_t> png;
                const PNGOptions options{filter, 1, strategy};
                ASSERT_TRUE(EncodePNG(original, png, options).IsOk());
                Image decoded;
                const Status status = DecodeImage(png.data(), png.size(), decoded);
                ASSERT_TRUE(status.IsOk()) << status.Message();
                EXPECT_EQ(decoded.width, original.width);
                EXPECT_EQ(decoded.height, original.height);
                EXPECT_EQ(decoded.rgba, original.rgba) << "filter " << filter << " strategy " << strategy;
            }
        }
    }

    TEST(PNGWriter, ParallelDeflateChunksRoundTripExactlyAndDeterministically) {
        // 320x240 RGBA: 308 KiB of filtered rows, over the 256 KiB at which chunking starts.
        Image large(320, 240);
        for (std::size_t i = 0; i < large.rgba.size(); ++i) {
            large.rgba[i] = static_cast<std::uint8_t>((i / 4) % 251 + (i % 4) * 3);
        }
        for (int chunks : {1, 2, 3, 4, 7}) {
            PNGOptions options;
            options.deflateChunks = chunks;
            std::vector<std::uint8_t> first;
            std::vector<std::uint8_t> second;
            ASSERT_TRUE(EncodePNG(large, first, options).IsOk());
            ASSERT_TRUE(EncodePNG(large, second, options).IsOk());
            EXPECT_EQ(first, second) << chunks << " chunks";
            Image decoded;
            const Status status = DecodeImage(first.data(), first.size(), decoded);
            ASSERT_TRUE(status.IsOk()) << chunks << " chunks: " << status.Message();
            EXPECT_EQ(decoded.rgba, large.rgba) << chunks << " chunks";
        }
    }

    TEST(PNGWriter, SameImageGivesIdenticalBytes) {
        const Image image = PNGWriterTests::Pattern();
        std::vector<std::uint8_t> first;
        std::vector<std::uint8_t> second;
        ASSERT_TRUE(EncodePNG(image, first).IsOk());
        ASSERT_TRUE(EncodePNG(image, second).IsOk());
        EXPECT_EQ(first, second);
        const std::uint8_t signature[] = {137, 80, 78, 71, 13, 10, 26, 10};
        ASSERT_GT(first.size(), sizeof signature);
        EXPECT_TRUE(std::equal(std::begin(signature), std::end(signature), first.begin()));
    }

    TEST(PNGWriter, EmptyOrInconsistentImageIsAnError) {
        std::vector<std::uint8_t> png;
        EXPECT_FALSE(EncodePNG(Image(), png).IsOk());
        Image wrong(4, 4);
        wrong.rgba.pop_back();
        EXPECT_FALSE(EncodePNG(wrong, png).IsOk());
    }

    TEST(PNGWriter, OptionsOutOfRangeAreAnError) {
        std::vector<std::uint8_t> png;
        const Image image(2, 2);
        EXPECT_FALSE(EncodePNG(image, png, PNGOptions{5, 1, 0}).IsOk());
        EXPECT_FALSE(EncodePNG(image, png, PNGOptions{1, 10, 0}).IsOk());
        EXPECT_FALSE(EncodePNG(image, png, PNGOptions{1, 1, 9}).IsOk());
        EXPECT_FALSE(EncodePNG(image, png, PNGOptions{1, 1, 0, 0}).IsOk());
    }

    TEST(PNGWriter, WritePNGThenReadImageGivesThePixelsBack) {
        ScratchDirectory::Scratch dir;
        const Image original = PNGWriterTests::Pattern();
        const auto file = dir.path / "frame.png";
        const Status written = WritePNG(file, original);
        ASSERT_TRUE(written.IsOk()) << written.Message();
        Image decoded;
        const Status read = ReadImage(file, decoded);
        ASSERT_TRUE(read.IsOk()) << read.Message();
        EXPECT_EQ(decoded.rgba, original.rgba);
        EXPECT_EQ(dir.Entries(), std::vector<std::string>{"frame.png"});  // no temporary left
    }

    TEST(PNGWriter, FailureIntoAMissingDirectoryNamesThePathAndLeavesNothing) {
        ScratchDirectory::Scratch dir;
        const auto file = dir.path / "missing" / "frame.png";
        const Status status = WritePNG(file, PNGWriterTests::Pattern());
        ASSERT_FALSE(status.IsOk());
        EXPECT_NE(status.Message().find(file.string()), std::string::npos) << status.Message();
        EXPECT_NE(status.Message().find("No such file or directory"), std::string::npos) << status.Message();
        EXPECT_TRUE(dir.Entries().empty());
    }

    TEST(ImageReader, MissingFileNamesThePathAndReason) {
        Image image;
        const Status status = ReadImage("/nonexistent/golden.png", image);
        ASSERT_FALSE(status.IsOk());
        EXPECT_EQ(status.Message(), "/nonexistent/golden.png: cannot read image: No such file or directory");
    }

    TEST(ImageReader, NotAnImageIsReportedWithThePath) {
        ScratchDirectory::Scratch dir;
        const auto file = dir.path / "text.png";
        std::ofstream(file) << "not a png";
        Image image;
        const Status status = ReadImage(file, image);
        ASSERT_FALSE(status.IsOk());
        EXPECT_EQ(status.Message().rfind(file.string() + ": image decode: ", 0), 0u) << status.Message();
    }
}  // namespace PNGWriterTests
