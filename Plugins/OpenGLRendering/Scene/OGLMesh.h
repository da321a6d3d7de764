#pragma once
// GPU meshes through the GL function table: a static indexed mesh (OGLMesh) and a vertex stream
// rewritten every frame for debug lines, text and overlays (OGLVertexStream).
#include <cstddef>
#include <vector>

#include "GLFunctions.h"
#include "MeshGeneration.h"
#include "Status.h"

namespace NCL::Rendering {
    // Vertex attribute locations shared by every shader of the scene renderer.
    namespace MeshAttribute {
        constexpr GLuint Position = 0;
        constexpr GLuint Normal = 1;
        constexpr GLuint TexCoord = 2;
        constexpr GLuint Colour = 3;
    }

    // An indexed triangle mesh: one VAO, one interleaved VBO (position, normal, uv: 8 floats) and
    // an EBO of 32-bit indices.
    class OGLMesh {
    public:
        explicit OGLMesh(const GLFunctions& gl) : gl(gl) {}
        OGLMesh(const OGLMesh&) = delete;
        OGLMesh& operator=(const OGLMesh&) = delete;
        ~OGLMesh() { Destroy(); }

        // Uploads `data` (replacing what was there). Fails on an empty mesh, mismatched attribute
        // counts or an index out of range, naming which.
        Status Upload(const MeshData& data);
        void Destroy();
        // Draws every triangle with the currently bound program.
        void Draw() const;

        GLsizei IndexCount() const { return indexCount; }

    private:
        const GLFunctions& gl;
        GLuint vao = 0;
        GLuint vbo = 0;
        GLuint ebo = 0;
        GLsizei indexCount = 0;
    };

    // Vertices streamed each frame through a VBO that grows as needed; the layout is given once as
    // (location, component count) float attributes, packed in that order.
    class OGLVertexStream {
    public:
        struct Attribute {
            GLuint location;
            GLint components;
        };

        explicit OGLVertexStream(const GLFunctions& gl) : gl(gl) {}
        OGLVertexStream(const OGLVertexStream&) = delete;
        OGLVertexStream& operator=(const OGLVertexStream&) = delete;
        ~OGLVertexStream() { Destroy(); }

        void Create(const std::vector<Attribute>& layout);
        void Destroy();
        // Uploads `floats` (a whole number of vertices) and draws them as `mode` primitives.
        void Draw(GLenum mode, const std::vector<float>& floats);

        size_t Capacity() const { return capacityBytes; }

    private:
        const GLFunctions& gl;
        GLuint vao = 0;
        GLuint vbo = 0;
        GLsizei stride = 0;  // floats per vertex
        size_t capacityBytes = 0;
    };
}
