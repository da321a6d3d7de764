#pragma once
#include "CollisionVolume.h"
#include "TriangleMesh.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    // A triangle mesh placed at the pose's position and orientation (the transform's scale is
    // ignored, as for every volume: vertices are in world units). A mesh is a surface: a ray
    // hits its nearest triangle, and there is no "inside" (hitFromInside has no effect). Whether
    // triangles seen from behind are hit is the volume's back-face setting. Its world bounds are
    // the base class's rotated local vertex box.
    class MeshVolume : public CollisionVolume {
    public:
        // `source`: the OBJ file the mesh was read from, for the scene dump (empty: unknown, and
        // the dump names no file).
        explicit MeshVolume(std::shared_ptr<const TriangleMesh> mesh, bool cullBackFaces = false,
                            std::string source = {})
            : CollisionVolume(VolumeType::Mesh), mesh(std::move(mesh)), cullBackFaces(cullBackFaces),
              source(std::move(source)) {}

        const TriangleMesh& GetMesh() const { return *mesh; }
        const std::shared_ptr<const TriangleMesh>& GetSharedMesh() const { return mesh; }
        bool CullsBackFaces() const { return cullBackFaces; }
        const std::string& GetSource() const { return source; }

        bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside = false) const override;
        bool LocalBounds(VolumeBounds& out) const override;  // the vertex box
        void Describe(VolumeWriter& out) const override;     // obj (the source), cullBackFaces
        VolumeDrawing Drawing() const override;              // the mesh itself

    protected:
        std::shared_ptr<const TriangleMesh> mesh;  // never null
        bool cullBackFaces;
        std::string source;
    };
}
