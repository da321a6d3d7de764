#include "FuzzTargets.h"

#include "OBJLoader.h"

#include <string>

int NCL::Fuzz::ObjTarget(const std::uint8_t* data, std::size_t size) {
    using namespace NCL::CSC8503;
    std::shared_ptr<const TriangleMesh> mesh;
    std::string error;
    const std::string text(reinterpret_cast<const char*>(data), size);
    if (!LoadOBJFromText(text, "fuzz.obj", mesh, error)) {
        if (mesh || error.rfind("fuzz.obj:", 0) != 0) {   // "fuzz.obj: ..." or "fuzz.obj:LINE: ..."
            return Fail("a failed OBJ load left a mesh or did not name the file");
        }
        return 0;
    }
    // A loaded mesh is valid: every index in range, and a ray through its bounds is safe.
    const auto vertices = mesh->Vertices();
    for (const std::uint32_t i : mesh->Indices()) {
        if (i >= vertices.size()) {
            return Fail("a loaded mesh has an index out of range");
        }
    }
    RayCollision c;
    const Maths::Vector3 centre = (mesh->BoundsMin() + mesh->BoundsMax()) * 0.5f;
    mesh->RaycastLocal(Ray(centre + Maths::Vector3(0, 0, 1e3f), Maths::Vector3(0, 0, -1)), c, false);
    return 0;
}
