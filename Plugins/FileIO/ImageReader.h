#pragma once
// Image input through stb_image, always converted to 8-bit RGBA with row 0 at the top. For
// golden-image comparisons and textures. PNG only: the project's images are all PNG, and every
// other stb_image decoder is attack surface for hostile files (tests/fuzz/). Images wider or
// taller than MaxDecodedImageSide, or of more than MaxDecodedImagePixels, are refused from their
// header, before any pixel memory is allocated.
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
    // Reads and decodes a file: "<path>: <strerror>" when it cannot be read, "<path>: <stb's
    // reason>" when it is not an image stb_image understands.
    Status ReadImage(const std::filesystem::path& path, Image& out);
}
