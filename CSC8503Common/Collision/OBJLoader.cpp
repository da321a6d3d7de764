#include "OBJLoader.h"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

using namespace NCL::CSC8503;

bool NCL::CSC8503::LoadOBJ(const std::string& path, std::shared_ptr<const TriangleMesh>& out, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = path + ": cannot read: " + std::strerror(errno);
        return false;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        error = path + ": cannot read: " + std::strerror(errno);
        return false;
    }
    return LoadOBJFromText(text, path, out, error);
}

bool NCL::CSC8503::LoadOBJFromText(const std::string& text, const std::string& path, std::shared_ptr<const TriangleMesh>& out,
                          std::string& error) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // Materials are not used: an empty material text means "mtllib" lines load nothing from disk.
    if (!reader.ParseFromString(text, std::string(), config)) {
        error = path + ": " + (reader.Error().empty() ? std::string("not an OBJ file") : reader.Error());
        while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) {
            error.pop_back();
        }
        return false;
    }

    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    std::vector<Maths::Vector3> vertices(attrib.vertices.size() / 3);
    for (size_t i = 0; i < vertices.size(); ++i) {
        vertices[i] = Maths::Vector3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
    }
    std::vector<std::uint32_t> indices;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        size_t offset = 0;
        for (const unsigned char faceVertices : shape.mesh.num_face_vertices) {
            if (faceVertices == 3) {
                for (size_t k = 0; k < 3; ++k) {
                    const int index = shape.mesh.indices[offset + k].vertex_index;
                    indices.push_back(index < 0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(index));
                }
            }
            offset += faceVertices;  // faces that did not triangulate are skipped
        }
    }
    auto mesh = std::make_shared<TriangleMesh>();
    if (!TriangleMesh::Create(std::move(vertices), std::move(indices), *mesh, error)) {
        error = path + ": " + error;
        return false;
    }
    out = std::move(mesh);
    return true;
}
