#pragma once
// A 2D RGBA8 texture, loaded from an image file through stb_image (ImageReader.h), repeating,
// trilinear filtered with mipmaps.
#include <filesystem>

#include "GLFunctions.h"
#include "Image.h"
#include "Status.h"

namespace NCL::Rendering {
    class OGLTexture {
    public:
        explicit OGLTexture(const GLFunctions& gl) : gl(gl) {}
        OGLTexture(const OGLTexture&) = delete;
        OGLTexture& operator=(const OGLTexture&) = delete;
        ~OGLTexture() { Destroy(); }

        // "<path>: <reason>" when the file cannot be read or decoded.
        Status Load(const std::filesystem::path& path);
        Status Upload(const Image& image);
        void Destroy();
        void Bind(GLuint unit) const;

        GLuint Handle() const { return texture; }
        int Width() const { return width; }
        int Height() const { return height; }

    private:
        const GLFunctions& gl;
        GLuint texture = 0;
        int width = 0;
        int height = 0;
    };
}
