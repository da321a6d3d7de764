#include "GameTechRenderer.h"

#include "CollisionVolume.h"
#include "Debug.h"
#include "OverlayGeometry.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

namespace {
    // Line width in pixels on a picture `height` rows tall: 2.5 at 720.
    float LineWidth(int height) { return std::max(1.5f, static_cast<float>(height) * (2.5f / 720.0f)); }

    struct Bounds {
        Vector3 min{FLT_MAX, FLT_MAX, FLT_MAX};
        Vector3 max{-FLT_MAX, -FLT_MAX, -FLT_MAX};
        bool Empty() const { return min.x > max.x; }
        void Add(const Vector3& p) {
            min = Vector3::Min(min, p);
            max = Vector3::Max(max, p);
        }
    };

    // The world-space box around an object's volume (CollisionVolume::WorldBounds); false when
    // the volume has no finite box.
    bool ObjectBounds(const GameObject& o, Bounds& out) {
        VolumeBounds box;
        if (!o.GetBoundingVolume()->WorldBounds(o.GetTransform(), box)) {
            return false;
        }
        out.Add(box.centre - box.halfExtents);
        out.Add(box.centre + box.halfExtents);
        return true;
    }

    void SetMatrix(const GLFunctions& gl, GLint location, const Matrix4& m) {
        gl.glUniformMatrix4fv(location, 1, GL_FALSE, m.array);
    }
    void SetVector3(const GLFunctions& gl, GLint location, const Vector3& v) {
        const float f[3] = {v.x, v.y, v.z};
        gl.glUniform3fv(location, 1, f);
    }
    void SetVector4(const GLFunctions& gl, GLint location, const Vector4& v) {
        const float f[4] = {v.x, v.y, v.z, v.w};
        gl.glUniform4fv(location, 1, f);
    }
}

GameTechRenderer::GameTechRenderer(HeadlessContext& context, const GameTechRendererOptions& options)
    : OGLRenderer(context, options.width, options.height, options.samples), options(options), pickBuffer(gl),
      sceneShader(gl),
      shadowShader(gl), pickShader(gl), lineShader(gl), overlayShader(gl), cubeMesh(gl),
      checkerboard(gl), lineStream(gl), overlayStream(gl), sceneCopy(gl) {}

GameTechRenderer::~GameTechRenderer() {
    if (shadowFBO) gl.glDeleteFramebuffers(1, &shadowFBO);
    if (shadowTexture) gl.glDeleteTextures(1, &shadowTexture);
}

Status GameTechRenderer::Create(HeadlessContext& context, const GameTechRendererOptions& options,
                                std::unique_ptr<GameTechRenderer>& out) {
    std::unique_ptr<GameTechRenderer> r(new GameTechRenderer(context, options));
    if (Status s = r->Init(); !s) {
        return s;
    }
    out = std::move(r);
    return Status::Ok();
}

Status GameTechRenderer::Init() {
    const std::filesystem::path shaders = options.assetDir / "Shaders";
    if (Status s = sceneShader.Load(shaders, "scene.vert", "scene.frag"); !s) return s;
    if (Status s = shadowShader.Load(shaders, "shadow.vert", "shadow.frag"); !s) return s;
    if (Status s = pickShader.Load(shaders, "pick.vert", "pick.frag"); !s) return s;
    if (Status s = lineShader.Load(shaders, "debugline.vert", "debugline.frag", "debugline.geom"); !s) return s;
    if (Status s = overlayShader.Load(shaders, "overlay.vert", "overlay.frag"); !s) return s;
    if (Status s = checkerboard.Load(options.assetDir / "Textures" / "checkerboard.png"); !s) return s;
    if (Status s = cubeMesh.Upload(MeshGeneration::Cube()); !s) return s;

    lineStream.Create({{MeshAttribute::Position, 3}, {MeshAttribute::Colour, 4}});
    overlayStream.Create({{MeshAttribute::Position, 2}, {MeshAttribute::Colour, 4}});

    options.shadowMapSize = std::max(options.shadowMapSize, 16);
    if (Status s = AllocateShadowMap(ShadowMapSide(Width(), Height(), options.shadowMapSize)); !s) return s;
    if (Status s = InitFrame(); !s) return s;
    return CheckGL("renderer set-up");
}

int GameTechRenderer::ShadowMapSide(int width, int height, int largest) {
    const int wanted = 4 * std::max(width, height);
    int side = 256;
    while (side < wanted && side < largest) {
        side *= 2;
    }
    return std::min(side, std::max(largest, 16));
}

Status GameTechRenderer::AllocateShadowMap(int side) {
    if (side == shadowSide && shadowFBO) {
        return Status::Ok();
    }
    if (!shadowTexture) gl.glGenTextures(1, &shadowTexture);
    gl.glBindTexture(GL_TEXTURE_2D, shadowTexture);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, side, side, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl.glBindTexture(GL_TEXTURE_2D, 0);
    if (!shadowFBO) gl.glGenFramebuffers(1, &shadowFBO);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, shadowFBO);
    gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTexture, 0);
    gl.glDrawBuffer(GL_NONE);
    gl.glReadBuffer(GL_NONE);
    const GLenum complete = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (complete != GL_FRAMEBUFFER_COMPLETE) {
        shadowSide = 0;
        return Status::Error("shadow map framebuffer " + std::to_string(side) + "x" + std::to_string(side) +
                             " incomplete (status 0x" + std::to_string(complete) + ")");
    }
    shadowSide = side;
    ForgetShadowMap();
    return Status::Ok();
}

Status GameTechRenderer::OnResize(int width, int height) {
    ForgetFrame();
    frameOverlay.Clear();
    if (Status s = AllocateShadowMap(ShadowMapSide(width, height, options.shadowMapSize)); !s) {
        return s;
    }
    return pickBuffer.Create(width, height, 1);
}

void GameTechRenderer::FitLight(const std::vector<DrawItem>& items) {
    const Vector3 dir = options.lightDirection.Normalised();
    Bounds casters;
    Bounds all;
    Bounds floor;
    int floors = 0;
    bool floorsClosed = true;
    for (const DrawItem& item : items) {
        Bounds b;
        if (!ObjectBounds(*item.object, b)) {
            continue;
        }
        all.Add(b.min);
        all.Add(b.max);
        if (item.object->GetLayer() != options.floorLayer) {
            casters.Add(b.min);
            casters.Add(b.max);
        } else {
            floor.Add(b.min);
            floor.Add(b.max);
            ++floors;
            floorsClosed = floorsClosed && item.Closed();
        }
    }
    // One convex floor lit from above with every caster above its top: a ray from any surface
    // point towards the light rises and never meets the floor, and the floor's own faces that
    // turn away from the light are unlit by the shading alone, so its depths decide nothing.
    floorOnlyReceives = floors == 1 && floorsClosed && dir.y < 0.0f && !casters.Empty() && casters.min.y >= floor.max.y;
    if (casters.Empty()) {
        casters = all;
    }
    if (all.Empty()) {
        lightViewProj = Matrix4();
        lightPixelsPerUnit = static_cast<float>(shadowSide) * 0.5f;
        return;
    }
    const Vector3 centre = (casters.min + casters.max) * 0.5f;
    const Vector3 up = std::fabs(dir.y) > 0.99f ? Vector3(0, 0, 1) : Vector3(0, 1, 0);
    const Matrix4 view = Matrix4::BuildViewMatrix(centre - dir * 10.0f, centre, up);
    auto corners = [](const Bounds& b, auto&& f) {
        for (int i = 0; i < 8; ++i) {
            f(Vector3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z));
        }
    };
    Bounds lightCasters;
    corners(casters, [&](const Vector3& p) { lightCasters.Add(view * p); });
    Bounds lightAll;
    corners(all, [&](const Vector3& p) { lightAll.Add(view * p); });
    const float margin = 1.0f;
    const float spanX = lightCasters.max.x - lightCasters.min.x + 2.0f * margin;
    const float spanY = lightCasters.max.y - lightCasters.min.y + 2.0f * margin;
    lightPixelsPerUnit = static_cast<float>(shadowSide) / std::max(std::min(spanX, spanY), 1e-6f);
    const Matrix4 proj = Matrix4::Orthographic(lightCasters.min.x - margin, lightCasters.max.x + margin,
                                               lightCasters.min.y - margin, lightCasters.max.y + margin,
                                               -lightAll.max.z - margin, -lightAll.min.z + margin);
    lightViewProj = proj * view;
}

void GameTechRenderer::DrawShadowMap(const std::vector<DrawItem>& items) {
    ++shadowPasses;
    gl.glBindFramebuffer(GL_FRAMEBUFFER, shadowFBO);
    gl.glViewport(0, 0, shadowSide, shadowSide);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glDepthMask(GL_TRUE);
    gl.glClearDepth(1.0);
    gl.glClear(GL_DEPTH_BUFFER_BIT);
    // A closed mesh's nearest faces to the light are its front faces: back faces culled change
    // no depth. Triangle meshes may be open and are drawn two-sided.
    gl.glCullFace(GL_BACK);
    gl.glFrontFace(GL_CCW);
    gl.glEnable(GL_POLYGON_OFFSET_FILL);
    gl.glPolygonOffset(2.0f, 4.0f);
    shadowShader.Bind();
    SetMatrix(gl, shadowShader.Uniform("lightViewProjMatrix"), lightViewProj);
    const GLint model = shadowShader.Uniform("modelMatrix");
    for (const DrawItem& item : items) {
        if (floorOnlyReceives && item.object->GetLayer() == options.floorLayer) {
            continue;
        }
        if (item.Closed()) {
            gl.glEnable(GL_CULL_FACE);
        } else {
            gl.glDisable(GL_CULL_FACE);
        }
        SetMatrix(gl, model, item.model);
        item.shadowMesh->Draw();
    }
    gl.glDisable(GL_POLYGON_OFFSET_FILL);
}

void GameTechRenderer::DrawScene(const std::vector<DrawItem>& items, const Matrix4& viewProj, const Vector3& cameraPos) {
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glDepthMask(GL_TRUE);
    gl.glEnable(GL_CULL_FACE);
    gl.glCullFace(GL_BACK);
    gl.glFrontFace(GL_CCW);
    gl.glDisable(GL_BLEND);

    sceneShader.Bind();
    const OGLShader& s = sceneShader;
    SetMatrix(gl, s.Uniform("viewProjMatrix"), viewProj);
    const Matrix4 bias = Matrix4::Translation(Vector3(0.5f, 0.5f, 0.5f)) * Matrix4::Scale(Vector3(0.5f, 0.5f, 0.5f));
    SetMatrix(gl, s.Uniform("shadowMatrix"), bias * lightViewProj);
    SetVector3(gl, s.Uniform("lightDirection"), -options.lightDirection.Normalised());
    SetVector3(gl, s.Uniform("lightColour"), options.lightColour);
    SetVector3(gl, s.Uniform("cameraPos"), cameraPos);
    const float texel = 1.0f / static_cast<float>(shadowSide);
    gl.glUniform1f(s.Uniform("shadowTexel"), texel);
    // One shadow-map texel in world units (the projection's x scale is 2 / width).
    gl.glUniform1f(s.Uniform("normalOffset"), 2.0f / std::max(lightViewProj(0, 0), 1e-6f) * texel * 1.5f);
    gl.glUniform1i(s.Uniform("diffuseTex"), 0);
    gl.glUniform1i(s.Uniform("shadowTex"), 1);
    checkerboard.Bind(0);
    gl.glActiveTexture(GL_TEXTURE1);
    gl.glBindTexture(GL_TEXTURE_2D, shadowTexture);

    const GLint model = s.Uniform("modelMatrix");
    const GLint normal = s.Uniform("normalMatrix");
    const GLint colour = s.Uniform("objectColour");
    const GLint strength = s.Uniform("textureStrength");
    const GLint worldUV = s.Uniform("worldUVScale");
    // The checkerboard texture holds 2x2 squares.
    const float floorUV = 1.0f / (2.0f * std::max(options.floorSquareSize, 1e-3f));
    // Nearest first, the floor last: hidden fragments fail the depth test before they are shaded.
    // Opaque surfaces under GL_LESS give the same picture in any order (but exact depth ties).
    std::vector<std::pair<float, const DrawItem*>> order;
    order.reserve(items.size());
    for (const DrawItem& item : items) {
        const bool floor = item.object->GetLayer() == options.floorLayer;
        order.emplace_back(floor ? INFINITY : (item.model.GetPositionVector() - cameraPos).LengthSquared(), &item);
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [distance, drawn] : order) {
        const DrawItem& item = *drawn;
        const bool floor = item.object->GetLayer() == options.floorLayer;
        SetMatrix(gl, model, item.model);
        SetMatrix(gl, normal, item.model.Inverse().Transposed());
        SetVector4(gl, colour, item.object->GetColour());
        gl.glUniform1f(strength, floor ? 1.0f : options.objectTextureStrength);
        gl.glUniform1f(worldUV, floor ? floorUV : 0.0f);
        item.mesh->Draw();
    }
    gl.glActiveTexture(GL_TEXTURE1);
    gl.glBindTexture(GL_TEXTURE_2D, 0);
    gl.glActiveTexture(GL_TEXTURE0);
    gl.glBindTexture(GL_TEXTURE_2D, 0);
}

void GameTechRenderer::BuildDebugLines() {
    const auto& lines = Debug::GetDebugLines();
    lineVertices.clear();
    lineVertices.reserve(lines.size() * 14);
    for (const Debug::DebugLineEntry& l : lines) {
        const Vector4& c = l.colour;
        lineVertices.insert(lineVertices.end(), {l.start.x, l.start.y, l.start.z, c.x, c.y, c.z, c.w,
                                                 l.end.x, l.end.y, l.end.z, c.x, c.y, c.z, c.w});
    }
}

void GameTechRenderer::DrawDebugLines(const Matrix4& viewProj) {
    if (lineVertices.empty()) {
        return;
    }
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LEQUAL);
    gl.glDepthMask(GL_FALSE);
    gl.glDisable(GL_CULL_FACE);
    lineShader.Bind();
    SetMatrix(gl, lineShader.Uniform("viewProjMatrix"), viewProj);
    const float viewport[2] = {static_cast<float>(Width()), static_cast<float>(Height())};
    gl.glUniform2fv(lineShader.Uniform("viewportSize"), 1, viewport);
    gl.glUniform1f(lineShader.Uniform("lineWidth"), LineWidth(Height()));
    gl.glUniform1f(lineShader.Uniform("depthBias"), 0.0002f);
    lineStream.Draw(GL_LINES, lineVertices);
    gl.glDepthMask(GL_TRUE);
}

void GameTechRenderer::BuildOverlay(const RenderFrameOptions& frame) {
    overlayVertices.clear();
    if (frame.debugText) {
        const float scale = Overlay::TextScale(Height());
        for (const Debug::DebugStringEntry& e : Debug::GetDebugStrings()) {
            Overlay::AppendText(overlayVertices, e.text, Overlay::ScreenToPixels(e.position, Width(), Height()),
                                scale, e.colour);
        }
    }
    if (frame.cursor) {
        Overlay::AppendCursor(overlayVertices, *frame.cursor, std::max(1.0f, static_cast<float>(Height()) / 720.0f * 1.5f));
    }
}

void GameTechRenderer::DrawOverlay() {
    if (overlayVertices.empty()) {
        return;
    }
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDisable(GL_CULL_FACE);
    gl.glEnable(GL_BLEND);
    gl.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    overlayShader.Bind();
    SetMatrix(gl, overlayShader.Uniform("projMatrix"),
              Matrix4::Orthographic(0.0f, static_cast<float>(Width()), static_cast<float>(Height()), 0.0f,
                                    -1.0f, 1.0f));
    overlayStream.Draw(GL_TRIANGLES, overlayVertices);
    gl.glDisable(GL_BLEND);
}

void GameTechRenderer::DrawWorld(const std::vector<DrawItem>& items, const RenderInputs& scene, const Matrix4& viewProj,
                                 const Vector3& cameraPos) {
    if (scene == frameScene && frameBare) {
        frameBuffer.Bind();
        return;
    }
    if (scene == copyScene && sceneCopy.CopyTo(frameBuffer)) {
        frameBuffer.Bind();
        frameScene = scene;
        frameBare = true;
        return;
    }
    RenderInputs shadow;
    shadow.Add(lightViewProj);
    shadow.Add(floorOnlyReceives);
    for (const DrawItem& item : items) {
        shadow.Add(item.shadowMesh);
        shadow.Add(item.model);
    }
    if (shadow != shadowDrawn) {
        DrawShadowMap(items);
        shadowDrawn = std::move(shadow);
    }
    const Vector4& sky = options.skyColour;
    BeginFrame(sky.x, sky.y, sky.z, 1.0f);
    DrawScene(items, viewProj, cameraPos);
    ++scenePasses;
    frameScene = scene;
    frameBare = true;
}

Status GameTechRenderer::Render(const GameWorld& world, const RenderFrameOptions& frame) {
    std::vector<DrawItem> items = CollectDrawItems(world);
    const Camera& camera = world.GetMainCamera();
    const float aspect = static_cast<float>(Width()) / static_cast<float>(Height());
    const Matrix4 viewProj = camera.BuildProjectionMatrix(aspect) * camera.BuildViewMatrix();
    FitLight(items);
    ChooseDetail(items, CameraDetail(camera, aspect, Height()), LightDetail(), options.detailPixels);

    // Everything DrawScene reads that varies (the options are fixed at Create).
    RenderInputs scene;
    scene.Add(viewProj);
    scene.Add(camera.GetPosition());
    scene.Add(lightViewProj);
    for (const DrawItem& item : items) {
        scene.Add(item.mesh);
        scene.Add(item.model);
        scene.Add(item.object->GetColour());
        scene.Add(item.object->GetLayer() == options.floorLayer);
    }
    lineVertices.clear();
    if (frame.debugLines) {
        BuildDebugLines();
    }
    BuildOverlay(frame);
    RenderInputs overlay;
    overlay.AddAll(lineVertices);
    overlay.AddAll(overlayVertices);
    if (scene == frameScene && overlay == frameOverlay) {
        return CheckGL("GameTechRenderer::Render");  // the frame holds this picture already
    }

    gl.glDisable(GL_DITHER);
    gl.glDisable(GL_SCISSOR_TEST);
    DrawWorld(items, scene, viewProj, camera.GetPosition());
    if (!lineVertices.empty() || !overlayVertices.empty()) {
        if (copyScene != scene) {  // keep the bare picture, for a later frame with other overlays
            if (sceneCopy.Width() != Width() || sceneCopy.Height() != Height() || sceneCopy.Samples() != Samples()) {
                (void)sceneCopy.Create(Width(), Height(), Samples());  // on failure CopyTo refuses: no copy
            }
            if (frameBuffer.CopyTo(sceneCopy)) {
                copyScene = scene;
            } else {
                copyScene.Clear();
            }
            frameBuffer.Bind();
        }
        DrawDebugLines(viewProj);
        DrawOverlay();
        frameBare = false;
    }
    frameOverlay = std::move(overlay);
    gl.glUseProgram(0);
    Status s = CheckGL("GameTechRenderer::Render");
    if (!s) {
        ForgetFrame();  // what the buffers hold is unknown
        frameOverlay.Clear();
    }
    return s;
}

Status GameTechRenderer::RenderEmptyFrame() {
    frameScene.Clear();
    frameOverlay.Clear();
    frameBare = false;
    const Vector4& sky = options.skyColour;
    BeginFrame(sky.x, sky.y, sky.z, 1.0f);
    return CheckGL("GameTechRenderer::RenderEmptyFrame");
}
