#include "OGLTexture.h"

#include "ImageReader.h"

using namespace NCL::Rendering;

Status OGLTexture::Load(const std::filesystem::path& path) {
    Image image;
    if (Status s = ReadImage(path, image); !s) {
        return s;
    }
    if (Status s = Upload(image); !s) {
        return Status::Error(path.string() + ": " + s.Message());
    }
    return Status::Ok();
}

Status OGLTexture::Upload(const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
        return Status::Error("texture upload: empty or inconsistent image");
    }
    Destroy();
    gl.glGenTextures(1, &texture);
    gl.glBindTexture(GL_TEXTURE_2D, texture);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    image.rgba.data());
    gl.glGenerateMipmap(GL_TEXTURE_2D);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.glBindTexture(GL_TEXTURE_2D, 0);
    width = image.width;
    height = image.height;
    return Status::Ok();
}

void OGLTexture::Destroy() {
    if (texture) {
        gl.glDeleteTextures(1, &texture);
        texture = 0;
    }
    width = height = 0;
}

void OGLTexture::Bind(GLuint unit) const {
    gl.glActiveTexture(GL_TEXTURE0 + unit);
    gl.glBindTexture(GL_TEXTURE_2D, texture);
}
