#include "OGLRenderer.h"

#include <cstdio>
#include <string>

using namespace NCL::Rendering;

OGLRenderer::OGLRenderer(HeadlessContext& context, int width, int height, int samples)
    : context(context), gl(context.GL()), frameBuffer(gl), width(width), height(height), samples(samples) {}

Status OGLRenderer::Resize(int newWidth, int newHeight) {
    if (Status s = frameBuffer.Create(newWidth, newHeight, samples); !s) {
        return s;
    }
    width = newWidth;
    height = newHeight;
    return OnResize(newWidth, newHeight);
}

Status OGLRenderer::ReadPixels(Image& out) {
    if (Status s = frameBuffer.Read(out); !s) {
        return s;
    }
    return CheckGL("OGLRenderer::ReadPixels");
}

Status OGLRenderer::ReadResolvedPixels(Image& out) {
    if (Status s = frameBuffer.ReadResolved(out); !s) {
        return s;
    }
    return CheckGL("OGLRenderer::ReadResolvedPixels");
}

void OGLRenderer::BeginFrame(float red, float green, float blue, float alpha) {
    frameBuffer.Bind();
    gl.glClearColor(red, green, blue, alpha);
    gl.glClearDepth(1.0);
    gl.glDepthMask(GL_TRUE);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Status OGLRenderer::CheckGL(const char* what) const {
    const GLenum error = gl.glGetError();
    if (error == GL_NO_ERROR) {
        return Status::Ok();
    }
    while (gl.glGetError() != GL_NO_ERROR) {
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", error);
    return Status::Error(std::string(what) + ": GL error " + hex);
}
