#include "VideoFormat.h"

#include <array>

namespace NCL::Rendering {
    namespace {
        constexpr std::array<VideoFormat, 3> Formats{{
            {".mp4", "mp4", "H.264", "libx264", true},
            {".webm", "webm", "VP9", "libvpx-vp9", true},
            {".gif", "gif", "GIF", "gif", false},
        }};
    }

    const VideoFormat* VideoFormatFor(std::string_view name) {
        for (const VideoFormat& f : Formats) {
            if (name.ends_with(f.extension) && name.size() > std::string_view(f.extension).size()) {
                return &f;
            }
        }
        return nullptr;
    }

    std::string KnownVideoFormats() { return ".mp4 (H.264), .webm (VP9) or .gif"; }

    std::string CheckVideoSize(const VideoFormat& format, int width, int height) {
        const std::string size = std::to_string(width) + "x" + std::to_string(height);
        if (width > MaxVideoSide || height > MaxVideoSide ||
            static_cast<long long>(width) * height > MaxVideoPixels) {
            return "a " + size + " window is too large for a video: at most " + std::to_string(MaxVideoSide) +
                   " pixels a side and 8192x4320 pixels in all (H.264 level 6.2)";
        }
        if (format.evenSize && (width % 2 != 0 || height % 2 != 0)) {
            return std::string(format.codec) + " in yuv420p needs an even width and height; the window is " + size +
                   " (make it even, or write a .gif)";
        }
        return {};
    }
}
