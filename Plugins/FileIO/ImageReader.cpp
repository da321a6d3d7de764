#include "ImageReader.h"

#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include "InputFile.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#define STBI_ONLY_PNG
#define STBI_MAX_DIMENSIONS 16384   // == MaxDecodedImageSide
#include "StbHeaders.h"

namespace NCL::Rendering {
    static_assert(STBI_MAX_DIMENSIONS == MaxDecodedImageSide);

    namespace {
        std::mutex decoderMutex;  // stbi_failure_reason is a global

        std::uint32_t ReadBigEndian32(const std::uint8_t* p) {
            return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
        }

        // Walks the PNG's chunks before stb_image sees them, for two faults of stb_image 2.27
        // found by tests/fuzz (each has its file under tests/fuzz/regressions/image/):
        //  - a chunk whose length runs past the end of the data makes stb_image grow its IDAT
        //    buffer to that length (up to 2 GiB from a 200-byte file) before it notices:
        //    `truncatedAt` is set to the chunk's offset and the caller refuses the file
        //    (chunk-length-past-end.png);
        //  - a zero-length first IDAT is copied to a null buffer (memcpy(NULL, p, 0), undefined
        //    behaviour): such chunks hold no data, so they are dropped (zero-length-idat.png).
        // Returns the PNG without empty IDAT chunks, or an empty vector when there are none.
        std::vector<std::uint8_t> WithoutEmptyIDAT(const std::uint8_t* data, std::size_t size, std::size_t& truncatedAt) {
            constexpr std::size_t signature = 8, header = 8, crc = 4;
            std::vector<std::uint8_t> copy;
            std::size_t at = signature;
            std::size_t copied = 0;   // bytes of `data` already in `copy`
            while (size >= header && at <= size - header) {
                const std::size_t length = ReadBigEndian32(data + at);
                const bool emptyIDAT = length == 0 && std::memcmp(data + at + 4, "IDAT", 4) == 0;
                if (length > size - at - header || size - at - header - length < crc) {
                    truncatedAt = at;
                    break;
                }
                const std::size_t next = at + header + length + crc;
                if (emptyIDAT) {
                    copy.insert(copy.end(), data + copied, data + at);
                    copied = next;
                }
                at = next;
                if (std::memcmp(data + at - length - header - crc + 4, "IEND", 4) == 0) {
                    break;   // whatever follows IEND is not the image's
                }
            }
            if (copied != 0) {
                copy.insert(copy.end(), data + copied, data + size);
            }
            return copy;
        }
    }

    Status DecodeImage(const std::uint8_t* data, std::size_t size, Image& out) {
        if (size > static_cast<std::size_t>(INT32_MAX)) {
            return Status::Error("image decode: input larger than 2 GiB");
        }
        std::size_t truncatedAt = 0;
        const std::vector<std::uint8_t> cleaned = WithoutEmptyIDAT(data, size, truncatedAt);
        if (truncatedAt != 0) {
            return Status::Error("image decode: PNG chunk at byte " + std::to_string(truncatedAt) +
                                 " runs past the end of the data (corrupt or truncated file)");
        }
        if (!cleaned.empty()) {
            data = cleaned.data();
            size = cleaned.size();
        }
        int width = 0;
        int height = 0;
        int channels = 0;
        std::lock_guard lock(decoderMutex);
        if (!stbi_info_from_memory(data, static_cast<int>(size), &width, &height, &channels)) {
            const char* reason = stbi_failure_reason();
            return Status::Error(std::string("image decode: ") + (reason ? reason : "unknown error"));
        }
        if (width < 1 || height < 1 || width > MaxDecodedImageSide || height > MaxDecodedImageSide ||
            static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > MaxDecodedImagePixels) {
            return Status::Error("image decode: " + std::to_string(width) + "x" + std::to_string(height) +
                                 " is larger than " + std::to_string(MaxDecodedImageSide) + "x" +
                                 std::to_string(MaxDecodedImageSide) + " or " +
                                 std::to_string(MaxDecodedImagePixels) + " pixels");
        }
        stbi_uc* pixels = stbi_load_from_memory(data, static_cast<int>(size), &width, &height, &channels, 4);
        if (!pixels) {
            const char* reason = stbi_failure_reason();
            return Status::Error(std::string("image decode: ") + (reason ? reason : "unknown error"));
        }
        if (width < 1 || height < 1 || width > MaxDecodedImageSide || height > MaxDecodedImageSide) {
            stbi_image_free(pixels);
            return Status::Error("image decode: decoder returned " + std::to_string(width) + "x" +
                                 std::to_string(height));
        }
        Image image(width, height);
        std::memcpy(image.rgba.data(), pixels, image.rgba.size());
        stbi_image_free(pixels);
        out = std::move(image);
        return Status::Ok();
    }

    Status ReadImage(const std::filesystem::path& path, Image& out) {
        std::string bytes;
        if (Status read = ReadInputFile(path, ImageInput, bytes); !read) {
            return read;
        }
        if (Status decoded = DecodeImage(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), out); !decoded) {
            return Status::Error(path.string() + ": " + decoded.Message());
        }
        return Status::Ok();
    }
}
