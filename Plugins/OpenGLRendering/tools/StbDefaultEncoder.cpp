#include "StbDefaultEncoder.h"

#include <cstdlib>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include "StbHeaders.h"

namespace NCL::Rendering::Tools {
    bool EncodeWithStbDefaults(const Image& image, std::vector<std::uint8_t>& out) {
        int length = 0;
        unsigned char* png = stbi_write_png_to_mem(image.rgba.data(), static_cast<int>(image.RowBytes()), image.width,
                                                   image.height, 4, &length);
        if (!png) {
            return false;
        }
        out.assign(png, png + length);
        STBIW_FREE(png);
        return true;
    }
}
