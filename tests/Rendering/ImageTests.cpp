// FlipRows: GL's bottom-up rows to the top-down rows of PNG and screen coordinates.
#include <gtest/gtest.h>

#include <vector>

#include "Image.h"

namespace ImageTests {
    using namespace NCL::Rendering;

    // One byte per row holding the row's index, plus a second byte so rows are wider than one.
    std::vector<std::uint8_t> Rows(int rows) {
        std::vector<std::uint8_t> data;
        for (int r = 0; r < rows; ++r) {
            data.push_back(static_cast<std::uint8_t>(r));
            data.push_back(static_cast<std::uint8_t>(100 + r));
        }
        return data;
    }

    TEST(FlipRows, EvenRowCountReversesEveryRow) {
        auto data = ImageTests::Rows(4);
        FlipRows(data.data(), 2, 4);
        EXPECT_EQ(data, (std::vector<std::uint8_t>{3, 103, 2, 102, 1, 101, 0, 100}));
    }

    TEST(FlipRows, OddRowCountKeepsTheMiddleRow) {
        auto data = ImageTests::Rows(3);
        FlipRows(data.data(), 2, 3);
        EXPECT_EQ(data, (std::vector<std::uint8_t>{2, 102, 1, 101, 0, 100}));
    }

    TEST(FlipRows, SingleRowAndEmptyImageAreUnchanged) {
        auto one = ImageTests::Rows(1);
        FlipRows(one.data(), 2, 1);
        EXPECT_EQ(one, ImageTests::Rows(1));
        FlipRows(nullptr, 2, 0);
    }

    TEST(FlipRows, FlippingTwiceIsTheIdentity) {
        Image image(5, 7);
        for (std::size_t i = 0; i < image.rgba.size(); ++i) {
            image.rgba[i] = static_cast<std::uint8_t>(i * 31);
        }
        const auto original = image.rgba;
        FlipRows(image.rgba.data(), image.RowBytes(), image.height);
        EXPECT_NE(image.rgba, original);
        FlipRows(image.rgba.data(), image.RowBytes(), image.height);
        EXPECT_EQ(image.rgba, original);
    }

    TEST(Image, PixelAddressesRowMajorFromTheTopLeft) {
        Image image(3, 2);
        EXPECT_EQ(image.rgba.size(), 24u);
        EXPECT_EQ(image.Pixel(0, 0), image.rgba.data());
        EXPECT_EQ(image.Pixel(2, 1), image.rgba.data() + (1 * 3 + 2) * 4);
    }
}  // namespace ImageTests
