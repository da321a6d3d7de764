#include "ImageReader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <vector>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace NCL::Rendering {
    namespace {
        std::mutex decoderMutex;  // stbi_failure_reason is a global
    }

    Status DecodeImage(const std::uint8_t* data, std::size_t size, Image& out) {
        if (size > static_cast<std::size_t>(INT32_MAX)) {
            return Status::Error("image decode: input larger than 2 GiB");
        }
        int width = 0;
        int height = 0;
        int channels = 0;
        std::lock_guard lock(decoderMutex);
        stbi_uc* pixels = stbi_load_from_memory(data, static_cast<int>(size), &width, &height, &channels, 4);
        if (!pixels) {
            const char* reason = stbi_failure_reason();
            return Status::Error(std::string("image decode: ") + (reason ? reason : "unknown error"));
        }
        Image image(width, height);
        std::memcpy(image.rgba.data(), pixels, image.rgba.size());
        stbi_image_free(pixels);
        out = std::move(image);
        return Status::Ok();
    }

    Status ReadImage(const std::filesystem::path& path, Image& out) {
        errno = 0;
        std::ifstream file(path, std::ios::binary);
        if (!file) {
            return Status::Error(path.string() + ": " + std::strerror(errno ? errno : ENOENT));
        }
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        if (file.bad()) {
            return Status::Error(path.string() + ": read failed: " + std::strerror(errno ? errno : EIO));
        }
        if (Status decoded = DecodeImage(bytes.data(), bytes.size(), out); !decoded) {
            return Status::Error(path.string() + ": " + decoded.Message());
        }
        return Status::Ok();
    }
}
