#include "OffscreenFramebuffer.h"

#include <string>

namespace NCL::Rendering {
    namespace {
        std::string FramebufferStatusName(GLenum status) {
            switch (status) {
                case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
                case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
                case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
                case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
                case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
                default: return "status " + std::to_string(status);
            }
        }
    }

    Status OffscreenFramebuffer::Create(int newWidth, int newHeight, int newSamples) {
        Destroy();
        GLint maxSize = 0;
        GLint maxSamples = 0;
        gl.glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
        gl.glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        if (newWidth < 1 || newHeight < 1 || newWidth > maxSize || newHeight > maxSize) {
            return Status::Error("framebuffer size " + std::to_string(newWidth) + "x" + std::to_string(newHeight) +
                                 " is outside 1.." + std::to_string(maxSize));
        }
        if (newSamples < 1 || (newSamples > 1 && newSamples > maxSamples)) {
            return Status::Error("framebuffer with " + std::to_string(newSamples) + " samples: GL_MAX_SAMPLES is " +
                                 std::to_string(maxSamples));
        }
        while (gl.glGetError() != GL_NO_ERROR) {
        }
        width = newWidth;
        height = newHeight;
        samples = newSamples;

        gl.glGenTextures(1, &colourTexture);
        gl.glBindTexture(GL_TEXTURE_2D, colourTexture);
        gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.glBindTexture(GL_TEXTURE_2D, 0);

        gl.glGenFramebuffers(1, &framebuffer);
        gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colourTexture, 0);
        if (samples == 1) {
            gl.glGenRenderbuffers(1, &depthRenderbuffer);
            gl.glBindRenderbuffer(GL_RENDERBUFFER, depthRenderbuffer);
            gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
            gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthRenderbuffer);
        }
        GLenum complete = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (complete != GL_FRAMEBUFFER_COMPLETE) {
            Destroy();
            return Status::Error("framebuffer incomplete: " + FramebufferStatusName(complete));
        }

        if (samples > 1) {
            gl.glGenRenderbuffers(1, &msaaColour);
            gl.glBindRenderbuffer(GL_RENDERBUFFER, msaaColour);
            gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
            gl.glGenRenderbuffers(1, &msaaDepth);
            gl.glBindRenderbuffer(GL_RENDERBUFFER, msaaDepth);
            gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
            gl.glGenFramebuffers(1, &msaaFramebuffer);
            gl.glBindFramebuffer(GL_FRAMEBUFFER, msaaFramebuffer);
            gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColour);
            gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaaDepth);
            complete = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
            if (complete != GL_FRAMEBUFFER_COMPLETE) {
                Destroy();
                return Status::Error("multisampled framebuffer incomplete: " + FramebufferStatusName(complete));
            }
        }
        gl.glBindRenderbuffer(GL_RENDERBUFFER, 0);
        if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
            Destroy();
            return Status::Error("framebuffer creation raised GL error " + std::to_string(error));
        }
        Bind();
        return Status::Ok();
    }

    void OffscreenFramebuffer::Destroy() {
        const bool any = framebuffer || msaaFramebuffer || colourTexture || depthRenderbuffer || msaaColour || msaaDepth;
        if (!any) {
            return;
        }
        gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
        const GLuint framebuffers[] = {framebuffer, msaaFramebuffer};
        const GLuint renderbuffers[] = {depthRenderbuffer, msaaColour, msaaDepth};
        gl.glDeleteFramebuffers(2, framebuffers);
        gl.glDeleteRenderbuffers(3, renderbuffers);
        gl.glDeleteTextures(1, &colourTexture);
        framebuffer = msaaFramebuffer = colourTexture = depthRenderbuffer = msaaColour = msaaDepth = 0;
        width = height = 0;
        samples = 1;
    }

    void OffscreenFramebuffer::Bind() const {
        gl.glBindFramebuffer(GL_FRAMEBUFFER, DrawFramebuffer());
        gl.glViewport(0, 0, width, height);
    }

    Status OffscreenFramebuffer::Read(Image& out) const {
        if (!framebuffer) {
            return Status::Error("framebuffer read before Create");
        }
        Resolve();
        return ReadResolved(out);
    }

    void OffscreenFramebuffer::Resolve() const {
        if (samples > 1 && framebuffer) {
            gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFramebuffer);
            gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
            gl.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            gl.glBindFramebuffer(GL_FRAMEBUFFER, DrawFramebuffer());
        }
    }

    bool OffscreenFramebuffer::CopyTo(const OffscreenFramebuffer& to) const {
        if (!framebuffer || !to.framebuffer || to.width != width || to.height != height || to.samples != samples) {
            return false;
        }
        gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, DrawFramebuffer());
        gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to.DrawFramebuffer());
        gl.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                             GL_NEAREST);
        gl.glBindFramebuffer(GL_FRAMEBUFFER, DrawFramebuffer());
        return true;
    }

    Status OffscreenFramebuffer::ReadResolved(Image& out) const {
        if (!framebuffer) {
            return Status::Error("framebuffer read before Create");
        }
        gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
        gl.glReadBuffer(GL_COLOR_ATTACHMENT0);
        gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
        if (out.width != width || out.height != height || out.rgba.size() != static_cast<size_t>(width) * height * 4) {
            out = Image(width, height);
        }
        gl.glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
        gl.glBindFramebuffer(GL_FRAMEBUFFER, DrawFramebuffer());
        if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
            return Status::Error("framebuffer readback raised GL error " + std::to_string(error));
        }
        FlipRows(out.rgba.data(), out.RowBytes(), height);
        return Status::Ok();
    }
}
