#include "FuzzTargets.h"

#include "ImageReader.h"

int NCL::Fuzz::ImageTarget(const std::uint8_t* data, std::size_t size) {
    using namespace NCL::Rendering;
    Image image;
    if (!DecodeImage(data, size, image)) {
        if (image.width != 0 || image.height != 0 || !image.rgba.empty()) {
            return Fail("a failed decode changed the output image");
        }
        return 0;
    }
    if (image.width < 1 || image.height < 1 || image.width > MaxDecodedImageSide ||
        image.height > MaxDecodedImageSide ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
        return Fail("a decoded image has bad dimensions or pixel bytes");
    }
    return 0;
}
