#pragma once
// Draws a GameWorld and the Debug lines and text into an off-screen framebuffer: the picture the
// user looks at, and a pick map that shows which object covers each pixel.
//
//   auto ctx = CreateHeadlessContext("auto").context;          // current on this thread
//   std::unique_ptr<GameTechRenderer> r;
//   Status s = GameTechRenderer::Create(*ctx, {.width = 1280, .height = 720}, r);
//   s = r->Render(world, {.cursor = Vector2(640, 360)});      // world + Debug + cursor
//   Image frame; s = r->ReadPixels(frame);                     // row 0 = top
//   Image pick;  s = r->RenderPickMap(world, pick);
//   int id = GameTechRenderer::PickIDAt(pick, x, y);           // world ID, -1 background
//
// Each active object is drawn as its volume's Drawing() at the volume's size (what a ray hits;
// the Transform's scale is unused). Spheres and capsules are tessellated per object for their
// size in the picture (and, apart, in the shadow map): their outline within detailPixels of the
// true one (MeshGeneration::SlicesFor); the pick map draws them at full detail. The same world gives the same pixels on one driver. The
// context passed to Create must stay current while the renderer is used and destroyed.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "AssetDir.h"
#include "CollisionVolume.h"
#include "GameWorld.h"
#include "TriangleMesh.h"
#include "HeadlessContext.h"
#include "Image.h"
#include "OGLRenderer.h"
#include "OffscreenFramebuffer.h"
#include "OGLMesh.h"
#include "OGLShader.h"
#include "OGLTexture.h"
#include "RenderInputs.h"
#include "Status.h"

namespace NCL::CSC8503 {
    struct GameTechRendererOptions {
        int width = 1280;
        int height = 720;
        int samples = 4;             // MSAA for the picture (the pick map is never multisampled)
        int shadowMapSize = 2048;    // the shadow map's largest side (ShadowMapSide)
        // The most a sphere's or capsule's outline may lie inside the true one, in pixels of the
        // picture or texels of the shadow map (level of detail); 0: always the finest mesh.
        float detailPixels = 0.25f;
        // Holds Shaders/ and Textures/ (AssetDir.h: the build's Assets/ by default).
        std::filesystem::path assetDir = DefaultAssetDir();
        Maths::Vector4 skyColour{0.53f, 0.72f, 0.90f, 1.0f};
        // The direction light travels (towards the scene); normalised on use.
        Maths::Vector3 lightDirection{0.45f, -1.0f, -0.3f};
        Maths::Vector3 lightColour{0.85f, 0.82f, 0.75f};
        // Objects on this layer get the full checkerboard and do not set the shadow map's extent.
        std::optional<int> floorLayer;
        float objectTextureStrength = 0.12f;  // how much checkerboard shows on other objects
        float floorSquareSize = 4.0f;         // world units per checkerboard square on the floor
    };

    struct RenderFrameOptions {
        bool debugLines = true;                // Debug::GetDebugLines()
        bool debugText = true;                 // Debug::GetDebugStrings()
        std::optional<Maths::Vector2> cursor;  // mouse pixel (top-left origin) to mark
    };

    class GameTechRenderer : public Rendering::OGLRenderer {
    public:
        // Loads shaders and the checkerboard from options.assetDir and creates the framebuffers.
        // Fails, naming the file or the GL object, without leaving a half-built renderer.
        static Rendering::Status Create(Rendering::HeadlessContext& context, const GameTechRendererOptions& options,
                                        std::unique_ptr<GameTechRenderer>& out);
        ~GameTechRenderer() override;

        // Resize (OGLRenderer) also recreates the pick map's framebuffer.

        // Draws `world` through its main camera, then Debug lines, text and the cursor as asked.
        // Fails with the GL error when the driver reports one.
        Rendering::Status Render(const GameWorld& world, const RenderFrameOptions& frame = {});
        // ReadPixels (OGLRenderer) gives the last Render's picture, resolved, row 0 at the top.

        // Clears the frame to the sky colour and draws nothing (a frame's floor cost).
        Rendering::Status RenderEmptyFrame();

        // The same view, each object in a flat colour encoding worldID + 1 (0: background), no
        // lighting, MSAA or overlays; the last Render's picture is left untouched. Drawn only when
        // its inputs differ from the last pick map's (RenderInputs.h), else that one is given.
        Rendering::Status RenderPickMap(const GameWorld& world, Rendering::Image& out);
        // worldID + 1 as 24 bits: red the low byte, blue the high byte.
        static std::array<std::uint8_t, 3> EncodePickID(int worldID);
        // The world ID a pick-map pixel shows, -1 for the background.
        static int DecodePickID(const std::uint8_t* rgba);
        // DecodePickID of pixel (x, y) (top-left origin); -1 outside the image.
        static int PickIDAt(const Rendering::Image& pickMap, int x, int y);

        // The light's view-projection of the last Render (for tests and tools).
        const Maths::Matrix4& LightViewProjection() const { return lightViewProj; }
        // The shadow map's side for a width x height picture: four texels per pixel of the longer
        // side (the light's box holds the whole scene, the view a part of it), as a power of two
        // from 256 to `largest` (2048 from 512 pixels up).
        static int ShadowMapSide(int width, int height, int largest);
        int ShadowMapSide() const { return shadowSide; }

        // Passes drawn since Create. A pass (shadow map, world, overlays) is skipped when its
        // inputs equal, bit for bit, those it last drew (RenderInputs.h).
        int ShadowPassesDrawn() const { return shadowPasses; }
        int ScenePassesDrawn() const { return scenePasses; }
        int PickPassesDrawn() const { return pickPasses; }
        // The next Render redraws the shadow map / the shadow map and the world's picture.
        void ForgetShadowMap() { shadowDrawn.Clear(); }
        void ForgetFrame() {
            ForgetShadowMap();
            pickDrawn.Clear();
            frameScene.Clear();
            copyScene.Clear();
        }

    private:
        GameTechRenderer(Rendering::HeadlessContext& context, const GameTechRendererOptions& options);
        Rendering::Status Init();

        struct DrawItem {
            const GameObject* object = nullptr;
            const Rendering::OGLMesh* mesh = nullptr;        // as the camera sees it (ChooseDetail)
            const Rendering::OGLMesh* shadowMesh = nullptr;  // as the light sees it
            Maths::Matrix4 model;
            VolumeDrawing::Shape shape = VolumeDrawing::Shape::None;
            float radius = 0.0f;      // Sphere, Capsule: the curvature's radius
            float halfHeight = 0.0f;  // Capsule: centre to tip
            // A generated solid (cube, sphere, capsule): its back faces are never the nearest.
            bool Closed() const { return shape != VolumeDrawing::Shape::TriangleMesh; }
        };
        // Pixels per world unit at unit distance (perspective) or anywhere (orthographic).
        struct DetailScale {
            Maths::Vector3 eye;
            float pixelsPerUnit = 1.0f;
            float nearPlane = 0.1f;
            bool perspective = true;
        };
        // Every drawable object, in world order: the cube's and triangle meshes' drawings set, the
        // curved ones left to ChooseDetail. Objects whose drawing cannot be made are left out.
        std::vector<DrawItem> CollectDrawItems(const GameWorld& world);
        // Sets mesh from `view` and shadowMesh from `light` within `maxDeviation` pixels (0: the
        // finest); an item without a mesh is dropped.
        void ChooseDetail(std::vector<DrawItem>& items, const DetailScale& view, const DetailScale& light,
                          float maxDeviation);
        // The camera's scale for a picture `height` pixels tall.
        static DetailScale CameraDetail(const Camera& camera, float aspect, int height);
        DetailScale LightDetail() const { return {Maths::Vector3(), lightPixelsPerUnit, 0.0f, false}; }
        const Rendering::OGLMesh* SphereMesh(int slices);
        const Rendering::OGLMesh* CapsuleMesh(float halfHeight, float radius, int slices);
        Rendering::Status AllocateShadowMap(int side);
        // The drawing of a MeshVolume's triangles, made on first use and kept while the mesh lives.
        const Rendering::OGLMesh* TriangleMeshDrawing(const std::shared_ptr<const TriangleMesh>& mesh);
        void FitLight(const std::vector<DrawItem>& items);
        void DrawShadowMap(const std::vector<DrawItem>& items);
        // The world's picture in the frame: from the copy, else drawn (shadow map as needed).
        void DrawWorld(const std::vector<DrawItem>& items, const RenderInputs& scene, const Maths::Matrix4& viewProj,
                       const Maths::Vector3& cameraPos);
        void DrawScene(const std::vector<DrawItem>& items, const Maths::Matrix4& viewProj, const Maths::Vector3& cameraPos);
        // Fill lineVertices and overlayVertices; Draw* draw what they hold.
        void BuildDebugLines();
        void BuildOverlay(const RenderFrameOptions& frame);
        void DrawDebugLines(const Maths::Matrix4& viewProj);
        void DrawOverlay();
        Rendering::Status OnResize(int width, int height) override;

        GameTechRendererOptions options;  // width and height as created; Width()/Height() track resizes

        Rendering::OffscreenFramebuffer pickBuffer;
        GLuint shadowFBO = 0;
        GLuint shadowTexture = 0;

        Rendering::OGLShader sceneShader;
        Rendering::OGLShader shadowShader;
        Rendering::OGLShader pickShader;
        Rendering::OGLShader lineShader;
        Rendering::OGLShader overlayShader;

        Rendering::OGLMesh cubeMesh;
        std::map<int, std::unique_ptr<Rendering::OGLMesh>> sphereMeshes;  // by slices
        // By half height, radius and slices.
        std::map<std::tuple<float, float, int>, std::unique_ptr<Rendering::OGLMesh>> capsuleMeshes;
        // Keyed by the shared mesh itself (holding it), so an address is never reused for another.
        std::map<std::shared_ptr<const TriangleMesh>, std::unique_ptr<Rendering::OGLMesh>> triangleMeshes;
        Rendering::OGLTexture checkerboard;

        Rendering::OGLVertexStream lineStream;
        Rendering::OGLVertexStream overlayStream;
        std::vector<float> lineVertices;
        std::vector<float> overlayVertices;

        Maths::Matrix4 lightViewProj;
        float lightPixelsPerUnit = 1.0f;  // shadow-map texels per world unit (FitLight)
        // The floor layer casts no shadow on anything (FitLight): left out of the shadow map.
        bool floorOnlyReceives = false;
        int shadowSide = 0;
        // What the shadow map, the frame's world picture (under frameOverlay's lines, text and
        // cursor) and sceneCopy were drawn from; empty when unknown.
        RenderInputs shadowDrawn;
        RenderInputs frameScene;
        RenderInputs frameOverlay;
        RenderInputs copyScene;
        bool frameBare = false;  // no lines, text or cursor drawn over the frame's world picture
        Rendering::OffscreenFramebuffer sceneCopy;  // the world's picture without overlays, made on need
        int shadowPasses = 0;
        int scenePasses = 0;
        int pickPasses = 0;
        RenderInputs pickDrawn;       // what pickImage was drawn from; empty when unknown
        Rendering::Image pickImage;
    };
}
