#pragma once
// Wavefront OBJ files as TriangleMeshes, read with tinyobjloader (Debian's libtinyobjloader-dev).
#include "TriangleMesh.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    // Every shape of the file as one mesh (triangulated; normals, UVs ignored). False with `error`
    // naming the path and reason: unreadable, a parse error with its line, or the mesh check.
    bool LoadOBJ(const std::string& path, std::shared_ptr<const TriangleMesh>& out, std::string& error);
    // The same from OBJ text already in memory; `name` stands for the path in messages.
    bool LoadOBJFromText(const std::string& text, const std::string& name, std::shared_ptr<const TriangleMesh>& out,
                         std::string& error);
}
