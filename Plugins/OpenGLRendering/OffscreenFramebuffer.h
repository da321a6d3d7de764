#pragma once
// The render target every backend draws into, so that all of them give the same pixels whatever
// their default framebuffer: RGBA8 colour and a 24-bit depth buffer (DEPTH24_STENCIL8), optionally
// multisampled (4x) with a resolve blit into a single-sampled RGBA8 texture before readback.
#include "GLFunctions.h"
#include "Image.h"
#include "Status.h"

namespace NCL::Rendering {
    class OffscreenFramebuffer {
    public:
        // `gl` must outlive this object; its context must be current for every call, including
        // the destructor.
        explicit OffscreenFramebuffer(const GLFunctions& gl) : gl(gl) {}
        OffscreenFramebuffer(const OffscreenFramebuffer&) = delete;
        OffscreenFramebuffer& operator=(const OffscreenFramebuffer&) = delete;
        ~OffscreenFramebuffer() { Destroy(); }

        // (Re)creates the attachments. `samples` is 1 (no multisampling) or more (4 is the usual
        // choice); it fails, with GL_MAX_SAMPLES in the message, when the driver cannot give that
        // many, and when the framebuffer is incomplete. Width and height must be 1..GL_MAX_RENDERBUFFER_SIZE.
        Status Create(int width, int height, int samples = 1);
        void Destroy();

        // Binds the framebuffer to draw into (the multisampled one when samples > 1) and sets the
        // viewport to cover it.
        void Bind() const;

        // Resolves (when multisampled), reads RGBA8 and flips rows so that row 0 is the top of
        // the picture. Leaves GL_FRAMEBUFFER bound to the draw framebuffer and pack alignment 1.
        // Read is Resolve then ReadResolved; the two apart let a benchmark time each.
        Status Read(Image& out) const;
        // Multisampled: blits the samples into the single-sampled colour texture (a no-op when
        // samples == 1). Leaves GL_FRAMEBUFFER bound to the draw framebuffer.
        void Resolve() const;
        // Reads the single-sampled colour as it stands (after Resolve when multisampled).
        Status ReadResolved(Image& out) const;
        // Copies colour and depth, every sample, into `to`, which must have the same size and
        // sample count (false otherwise, nothing copied). A same-format copy, so the pixels and
        // depths are exact. Leaves GL_FRAMEBUFFER bound to this draw framebuffer.
        bool CopyTo(const OffscreenFramebuffer& to) const;

        int Width() const { return width; }
        int Height() const { return height; }
        int Samples() const { return samples; }
        GLuint DrawFramebuffer() const { return samples > 1 ? msaaFramebuffer : framebuffer; }
        // The single-sampled colour texture (after Read, or after drawing when samples == 1).
        GLuint ColourTexture() const { return colourTexture; }

    private:
        const GLFunctions& gl;
        int width = 0;
        int height = 0;
        int samples = 1;
        GLuint framebuffer = 0;     // single-sampled: colour texture (+ depth when samples == 1)
        GLuint colourTexture = 0;
        GLuint depthRenderbuffer = 0;
        GLuint msaaFramebuffer = 0;  // samples > 1: multisampled colour and depth renderbuffers
        GLuint msaaColour = 0;
        GLuint msaaDepth = 0;
    };
}
