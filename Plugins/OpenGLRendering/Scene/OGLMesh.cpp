#include "OGLMesh.h"

#include <string>

using namespace NCL::Rendering;

Status OGLMesh::Upload(const MeshData& data) {
    const size_t n = data.positions.size();
    if (n == 0 || data.indices.empty()) {
        return Status::Error("mesh upload: empty mesh");
    }
    if (data.normals.size() != n || data.uvs.size() != n) {
        return Status::Error("mesh upload: " + std::to_string(n) + " positions but " +
                             std::to_string(data.normals.size()) + " normals and " + std::to_string(data.uvs.size()) +
                             " uvs");
    }
    for (std::uint32_t index : data.indices) {
        if (index >= n) {
            return Status::Error("mesh upload: index " + std::to_string(index) + " out of range (" +
                                 std::to_string(n) + " vertices)");
        }
    }
    Destroy();
    std::vector<float> interleaved;
    interleaved.reserve(n * 8);
    for (size_t i = 0; i < n; ++i) {
        interleaved.insert(interleaved.end(), {data.positions[i].x, data.positions[i].y, data.positions[i].z,
                                               data.normals[i].x, data.normals[i].y, data.normals[i].z,
                                               data.uvs[i].x, data.uvs[i].y});
    }
    gl.glGenVertexArrays(1, &vao);
    gl.glBindVertexArray(vao);
    gl.glGenBuffers(1, &vbo);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
                    GL_STATIC_DRAW);
    const GLsizei stride = 8 * sizeof(float);
    gl.glEnableVertexAttribArray(MeshAttribute::Position);
    gl.glVertexAttribPointer(MeshAttribute::Position, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.glEnableVertexAttribArray(MeshAttribute::Normal);
    gl.glVertexAttribPointer(MeshAttribute::Normal, 3, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.glEnableVertexAttribArray(MeshAttribute::TexCoord);
    gl.glVertexAttribPointer(MeshAttribute::TexCoord, 2, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(6 * sizeof(float)));
    gl.glGenBuffers(1, &ebo);
    gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                    data.indices.data(), GL_STATIC_DRAW);
    gl.glBindVertexArray(0);
    indexCount = static_cast<GLsizei>(data.indices.size());
    return Status::Ok();
}

void OGLMesh::Destroy() {
    if (ebo) gl.glDeleteBuffers(1, &ebo);
    if (vbo) gl.glDeleteBuffers(1, &vbo);
    if (vao) gl.glDeleteVertexArrays(1, &vao);
    ebo = vbo = vao = 0;
    indexCount = 0;
}

void OGLMesh::Draw() const {
    if (!vao) {
        return;
    }
    gl.glBindVertexArray(vao);
    gl.glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
    gl.glBindVertexArray(0);
}

void OGLVertexStream::Create(const std::vector<Attribute>& layout) {
    Destroy();
    stride = 0;
    for (const Attribute& a : layout) {
        stride += a.components;
    }
    gl.glGenVertexArrays(1, &vao);
    gl.glBindVertexArray(vao);
    gl.glGenBuffers(1, &vbo);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    GLsizei offset = 0;
    for (const Attribute& a : layout) {
        gl.glEnableVertexAttribArray(a.location);
        gl.glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, stride * static_cast<GLsizei>(sizeof(float)),
                                 reinterpret_cast<const void*>(static_cast<size_t>(offset) * sizeof(float)));
        offset += a.components;
    }
    gl.glBindVertexArray(0);
}

void OGLVertexStream::Destroy() {
    if (vbo) gl.glDeleteBuffers(1, &vbo);
    if (vao) gl.glDeleteVertexArrays(1, &vao);
    vbo = vao = 0;
    capacityBytes = 0;
}

void OGLVertexStream::Draw(GLenum mode, const std::vector<float>& floats) {
    if (!vao || stride == 0 || floats.size() < static_cast<size_t>(stride)) {
        return;
    }
    const size_t bytes = floats.size() * sizeof(float);
    gl.glBindVertexArray(vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    if (bytes > capacityBytes) {
        size_t grown = capacityBytes ? capacityBytes : 4096;
        while (grown < bytes) {
            grown *= 2;
        }
        gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(grown), nullptr, GL_STREAM_DRAW);
        capacityBytes = grown;
    }
    gl.glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), floats.data());
    gl.glDrawArrays(mode, 0, static_cast<GLsizei>(floats.size() / static_cast<size_t>(stride)));
    gl.glBindVertexArray(0);
}
