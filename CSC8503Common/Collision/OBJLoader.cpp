#include "OBJLoader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <string_view>

using namespace NCL::CSC8503;

namespace {
    // The first "v" line whose x, y or z is not a finite number, as "<line>: ...", or "".
    // tinyobjloader turns such a coordinate into 0 without a word.
    std::string BadVertex(const std::string& text) {
        std::size_t line = 0;
        for (std::size_t start = 0; start < text.size();) {
            std::size_t end = text.find('\n', start);
            if (end == std::string::npos) end = text.size();
            ++line;
            std::string_view row(text.data() + start, end - start);
            start = end + 1;
            const std::size_t first = row.find_first_not_of(" \t");
            if (first == std::string_view::npos || row.size() < first + 2 || row[first] != 'v' ||
                (row[first + 1] != ' ' && row[first + 1] != '\t')) {
                continue;
            }
            row.remove_prefix(first + 2);
            static constexpr const char* axes[] = {"x", "y", "z"};
            for (const char* axis : axes) {
                const std::size_t from = row.find_first_not_of(" \t\r");
                if (from == std::string_view::npos) {
                    return std::to_string(line) + ": vertex " + axis + " is missing";
                }
                row.remove_prefix(from);
                const std::size_t length = std::min(row.find_first_of(" \t\r"), row.size());
                const std::string token(row.substr(0, length));
                row.remove_prefix(length);
                char* stop = nullptr;
                const double value = std::strtod(token.c_str(), &stop);
                if (stop != token.c_str() + token.size() || !std::isfinite(value) || std::fabs(value) > FLT_MAX) {
                    const std::string shown = token.size() > 40 ? token.substr(0, 37) + "..." : token;
                    return std::to_string(line) + ": vertex " + axis + " '" + shown + "' is not a finite number";
                }
            }
        }
        return {};
    }
}

bool NCL::CSC8503::LoadOBJFromText(const std::string& text, const std::string& path, std::shared_ptr<const TriangleMesh>& out,
                          std::string& error) {
    if (const std::string bad = BadVertex(text); !bad.empty()) {
        error = path + ":" + bad;
        return false;
    }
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
