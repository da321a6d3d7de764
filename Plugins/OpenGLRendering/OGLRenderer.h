#pragma once
// The base of every renderer, as NCL's OGLRenderer is the base of GameTechRenderer: it owns the
// frame a renderer draws into (an OffscreenFramebuffer, since there is no window) and reads it
// back. A subclass draws its scene between BeginFrame and ReadPixels.
#include "GLFunctions.h"
#include "HeadlessContext.h"
#include "Image.h"
#include "OffscreenFramebuffer.h"
#include "Status.h"

namespace NCL::Rendering {
    class OGLRenderer {
    public:
        virtual ~OGLRenderer() = default;
        OGLRenderer(const OGLRenderer&) = delete;
        OGLRenderer& operator=(const OGLRenderer&) = delete;

        // Recreates the frame at a new size, then lets the subclass resize what it keeps (OnResize).
        // Fails, with the framebuffer's reason, for sizes the driver cannot give.
        Status Resize(int width, int height);
        int Width() const { return width; }
        int Height() const { return height; }
        int Samples() const { return samples; }

        // The last frame drawn (resolved when multisampled), row 0 at the top.
        Status ReadPixels(Image& out);
        // ReadPixels in its two steps, for timing each: the MSAA resolve (nothing when
        // single-sampled), then the readback of what was resolved.
        void ResolveFrame() { frameBuffer.Resolve(); }
        Status ReadResolvedPixels(Image& out);

    protected:
        // `context` must be current and outlive the renderer. Nothing is created until InitFrame.
        OGLRenderer(HeadlessContext& context, int width, int height, int samples);

        // Creates the frame at the constructor's size (subclasses call it from their set-up).
        Status InitFrame() { return Resize(width, height); }
        // Binds the frame, sets the viewport to it and clears colour (to the given RGBA) and depth.
        void BeginFrame(float red, float green, float blue, float alpha);
        // Called by Resize after the frame has been recreated at the new size.
        virtual Status OnResize(int /*newWidth*/, int /*newHeight*/) { return Status::Ok(); }
        // Ok, or "<what>: GL error 0x0502" for the first error the driver reports (all are drained).
        Status CheckGL(const char* what) const;

        HeadlessContext& context;
        const GLFunctions& gl;
        OffscreenFramebuffer frameBuffer;

    private:
        int width;
        int height;
        int samples;
    };
}
