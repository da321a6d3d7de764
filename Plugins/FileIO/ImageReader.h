#pragma once
// PNG input through stb_image (no other decoder: less attack surface), as 8-bit RGBA, row 0 at the
// top. Images past MaxDecodedImageSide or MaxDecodedImagePixels are refused from their header.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "Image.h"
#include "Status.h"

namespace NCL::Rendering {
    constexpr int MaxDecodedImageSide = 16384;                   // the largest window side
    constexpr std::size_t MaxDecodedImagePixels = std::size_t(1) << 26;   // 64 Mpixel, 256 MiB RGBA

    // Decodes `size` bytes of PNG; on failure `out` is untouched and the status gives the reason
    // ("image decode: <stb's reason>", or "image decode: WxH is larger than ...").
    Status DecodeImage(const std::uint8_t* data, std::size_t size, Image& out);
    // Reads (ReadInputFile, ImageInput) and decodes a file: the reader's message when it cannot be
    // read, "<path>: image decode: <stb's reason>" when it is not an image stb_image understands.
    Status ReadImage(const std::filesystem::path& path, Image& out);
}
