// GameTechRenderer's meshes: what each object is drawn with, and the level of detail of the
// curved ones (spheres and capsules), chosen per object for the camera and for the light.
#include "GameTechRenderer.h"

#include <algorithm>
#include <cmath>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

const OGLMesh* GameTechRenderer::SphereMesh(int slices) {
    auto it = sphereMeshes.find(slices);
    if (it != sphereMeshes.end()) {
        return it->second.get();
    }
    auto mesh = std::make_unique<OGLMesh>(gl);
    if (!mesh->Upload(MeshGeneration::Sphere(slices, MeshGeneration::StacksFor(slices)))) {
        return nullptr;
    }
    return sphereMeshes.emplace(slices, std::move(mesh)).first->second.get();
}

const OGLMesh* GameTechRenderer::CapsuleMesh(float halfHeight, float radius, int slices) {
    const auto key = std::make_tuple(halfHeight, radius, slices);
    auto it = capsuleMeshes.find(key);
    if (it != capsuleMeshes.end()) {
        return it->second.get();
    }
    auto mesh = std::make_unique<OGLMesh>(gl);
    if (!mesh->Upload(MeshGeneration::Capsule(halfHeight, radius, slices, MeshGeneration::StacksFor(slices) / 2))) {
        return nullptr;
    }
    return capsuleMeshes.emplace(key, std::move(mesh)).first->second.get();
}

const OGLMesh* GameTechRenderer::TriangleMeshDrawing(const std::shared_ptr<const TriangleMesh>& mesh) {
    auto it = triangleMeshes.find(mesh);
    if (it != triangleMeshes.end()) {
        return it->second.get();
    }
    const std::vector<Vector3> positions(mesh->Vertices().begin(), mesh->Vertices().end());
    const std::vector<std::uint32_t> indices(mesh->Indices().begin(), mesh->Indices().end());
    auto drawing = std::make_unique<OGLMesh>(gl);
    if (!drawing->Upload(MeshGeneration::FromTriangles(positions, indices))) {
        return nullptr;
    }
    return triangleMeshes.emplace(mesh, std::move(drawing)).first->second.get();
}

std::vector<GameTechRenderer::DrawItem> GameTechRenderer::CollectDrawItems(const GameWorld& world) {
    std::vector<DrawItem> items;
    items.reserve(world.GetObjectCount());
    for (const auto& owned : world.GetObjects()) {
        const GameObject& o = *owned;
        const CollisionVolume* v = o.GetBoundingVolume();
        if (!o.IsActive() || !v) {
            continue;
        }
        const VolumeDrawing d = v->Drawing();
        const Transform& t = o.GetTransform();
        const Matrix4 translation = Matrix4::Translation(t.GetPosition());
        const Matrix4 placed = d.rotates ? translation * Matrix4(t.GetOrientation()) : translation;
        DrawItem item;
        item.object = &o;
        item.shape = d.shape;
        switch (d.shape) {
            case VolumeDrawing::Shape::Cube:
                item.mesh = item.shadowMesh = &cubeMesh;
                item.model = placed * Matrix4::Scale(d.scale);
                break;
            case VolumeDrawing::Shape::Sphere:
                item.model = placed * Matrix4::Scale(d.scale);
                item.radius = std::max({d.scale.x, d.scale.y, d.scale.z});
                break;
            case VolumeDrawing::Shape::Capsule:
                item.model = placed;
                item.radius = d.capsuleRadius;
                item.halfHeight = d.capsuleHalfHeight;
                break;
            case VolumeDrawing::Shape::TriangleMesh:
                item.mesh = item.shadowMesh = d.mesh ? TriangleMeshDrawing(d.mesh) : nullptr;
                if (!item.mesh) continue;
                item.model = placed;
                break;
            case VolumeDrawing::Shape::None:
                continue;  // not drawn (compound volumes)
        }
        items.push_back(item);
    }
    return items;
}

GameTechRenderer::DetailScale GameTechRenderer::CameraDetail(const Camera& camera, float aspect, int height) {
    // Perspective: a length L at distance z covers L * P[1][1] * (height / 2) / z pixels.
    const Matrix4 proj = camera.BuildProjectionMatrix(aspect);
    DetailScale s;
    s.eye = camera.GetPosition();
    s.pixelsPerUnit = std::fabs(proj(1, 1)) * 0.5f * static_cast<float>(height);
    s.nearPlane = std::max(camera.GetNearPlane(), 1e-4f);
    s.perspective = true;
    return s;
}

void GameTechRenderer::ChooseDetail(std::vector<DrawItem>& items, const DetailScale& view, const DetailScale& light,
                                    float maxDeviation) {
    // The radius in pixels, from the object's nearest possible point (its centre less its reach).
    auto pixels = [](const DetailScale& s, const DrawItem& item) {
        if (!s.perspective) {
            return item.radius * s.pixelsPerUnit;
        }
        const Vector3 centre = item.model.GetPositionVector();
        const float reach = std::max(item.radius, item.halfHeight);
        const float distance = (centre - s.eye).Length() - reach;
        return distance <= s.nearPlane ? INFINITY : item.radius * s.pixelsPerUnit / distance;
    };
    auto mesh = [&](const DrawItem& item, int slices) -> const OGLMesh* {
        return item.shape == VolumeDrawing::Shape::Sphere ? SphereMesh(slices)
                                                          : CapsuleMesh(item.halfHeight, item.radius, slices);
    };
    size_t kept = 0;
    for (DrawItem& item : items) {
        if (item.shape == VolumeDrawing::Shape::Sphere || item.shape == VolumeDrawing::Shape::Capsule) {
            item.mesh = mesh(item, MeshGeneration::SlicesFor(pixels(view, item), maxDeviation));
            item.shadowMesh = mesh(item, MeshGeneration::SlicesFor(pixels(light, item), maxDeviation));
        }
        if (item.mesh && item.shadowMesh) {
            items[kept++] = item;
        }
    }
    items.resize(kept);
}
