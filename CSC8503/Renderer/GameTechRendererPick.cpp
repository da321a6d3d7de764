// GameTechRenderer's pick map: every object in a flat colour that encodes its world ID, drawn
// into its own single-sample framebuffer, and the decoding of a pick-map pixel.
#include "GameTechRenderer.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

std::array<std::uint8_t, 3> GameTechRenderer::EncodePickID(int worldID) {
    const std::uint32_t v = static_cast<std::uint32_t>(worldID + 1);
    return {static_cast<std::uint8_t>(v & 0xFF), static_cast<std::uint8_t>((v >> 8) & 0xFF),
            static_cast<std::uint8_t>((v >> 16) & 0xFF)};
}

int GameTechRenderer::DecodePickID(const std::uint8_t* rgba) {
    const int v = rgba[0] | (rgba[1] << 8) | (rgba[2] << 16);
    return v - 1;
}

int GameTechRenderer::PickIDAt(const Image& pickMap, int x, int y) {
    if (x < 0 || y < 0 || x >= pickMap.width || y >= pickMap.height) {
        return -1;
    }
    return DecodePickID(pickMap.Pixel(x, y));
}

Status GameTechRenderer::RenderPickMap(const GameWorld& world, Image& out) {
    std::vector<DrawItem> items = CollectDrawItems(world);
    const Camera& camera = world.GetMainCamera();
    const float aspect = static_cast<float>(Width()) / static_cast<float>(Height());
    const Matrix4 viewProj = camera.BuildProjectionMatrix(aspect) * camera.BuildViewMatrix();
    const DetailScale view = CameraDetail(camera, aspect, Height());
    ChooseDetail(items, view, view, 0.0f);  // the finest meshes: what the rays are checked against
    RenderInputs inputs;  // everything the pass reads that varies
    inputs.Add(viewProj);
    for (const DrawItem& item : items) {
        inputs.Add(item.mesh);
        inputs.Add(item.model);
        inputs.Add(item.object->GetWorldID());
    }
    if (inputs == pickDrawn && pickImage.width == Width() && pickImage.height == Height()) {
        out = pickImage;
        return Status::Ok();
    }
    pickDrawn.Clear();

    gl.glDisable(GL_DITHER);
    gl.glDisable(GL_BLEND);
    pickBuffer.Bind();
    gl.glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl.glClearDepth(1.0);
    gl.glDepthMask(GL_TRUE);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glEnable(GL_CULL_FACE);
    gl.glCullFace(GL_BACK);
    pickShader.Bind();
    gl.glUniformMatrix4fv(pickShader.Uniform("viewProjMatrix"), 1, GL_FALSE, viewProj.array);
    const GLint model = pickShader.Uniform("modelMatrix");
    const GLint colour = pickShader.Uniform("pickColour");
    for (const DrawItem& item : items) {
        const auto c = EncodePickID(item.object->GetWorldID());
        gl.glUniformMatrix4fv(model, 1, GL_FALSE, item.model.array);
        const float rgba[4] = {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f};
        gl.glUniform4fv(colour, 1, rgba);
        item.mesh->Draw();
    }
    gl.glUseProgram(0);
    if (Status s = pickBuffer.Read(out); !s) {
        return s;
    }
    frameBuffer.Bind();
    if (Status s = CheckGL("GameTechRenderer::RenderPickMap"); !s) {
        return s;
    }
    ++pickPasses;
    pickImage = out;
    pickDrawn = std::move(inputs);
    return Status::Ok();
}
