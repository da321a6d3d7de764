#include "MeshGeneration.h"

#include <algorithm>
#include <cmath>

using namespace NCL::Rendering;
using NCL::Maths::Vector2;
using NCL::Maths::Vector3;

namespace {
    constexpr float Pi = 3.14159265358979323846f;

    // One point of a profile in the (radius, y) half plane, with its outward normal there.
    struct ProfilePoint {
        float r;
        float y;
        float nr;
        float ny;
    };

    // Appends the triangle (a, b, c), wound so that its face normal agrees with the vertex normals
    // (counter-clockwise seen from outside); degenerate triangles (at poles) are dropped.
    void AddTriangle(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const Vector3 e1 = m.positions[b] - m.positions[a];
        const Vector3 e2 = m.positions[c] - m.positions[a];
        const Vector3 face = Vector3::Cross(e1, e2);
        if (face.LengthSquared() < 1e-14f) {
            return;
        }
        const Vector3 n = m.normals[a] + m.normals[b] + m.normals[c];
        if (Vector3::Dot(face, n) < 0.0f) {
            std::swap(b, c);
        }
        m.indices.insert(m.indices.end(), {a, b, c});
    }

    // Revolves `profile` (top to bottom) about the Y axis in `slices` steps. The seam vertices are
    // duplicated so that u runs from 0 to 1; v follows the profile's arc length.
    MeshData Lathe(const std::vector<ProfilePoint>& profile, int slices) {
        MeshData m;
        slices = std::max(slices, 3);
        std::vector<float> arc(profile.size(), 0.0f);
        for (size_t i = 1; i < profile.size(); ++i) {
            const float dr = profile[i].r - profile[i - 1].r;
            const float dy = profile[i].y - profile[i - 1].y;
            arc[i] = arc[i - 1] + std::sqrt(dr * dr + dy * dy);
        }
        const float total = arc.back() > 0.0f ? arc.back() : 1.0f;
        const std::uint32_t ring = static_cast<std::uint32_t>(slices) + 1;
        for (size_t i = 0; i < profile.size(); ++i) {
            const ProfilePoint& p = profile[i];
            for (int j = 0; j <= slices; ++j) {
                const float theta = 2.0f * Pi * static_cast<float>(j % slices) / static_cast<float>(slices);
                const float c = std::cos(theta);
                const float s = std::sin(theta);
                m.positions.emplace_back(p.r * c, p.y, p.r * s);
                m.normals.push_back(Vector3(p.nr * c, p.ny, p.nr * s).Normalised());
                m.uvs.emplace_back(static_cast<float>(j) / static_cast<float>(slices), arc[i] / total);
            }
        }
        for (std::uint32_t i = 0; i + 1 < profile.size(); ++i) {
            for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
                const std::uint32_t a = i * ring + j;
                const std::uint32_t b = (i + 1) * ring + j;
                const std::uint32_t c = (i + 1) * ring + j + 1;
                const std::uint32_t d = i * ring + j + 1;
                AddTriangle(m, a, b, c);
                AddTriangle(m, a, c, d);
            }
        }
        return m;
    }
}

int MeshGeneration::SlicesFor(float radius, float maxDeviation) {
    if (!std::isfinite(radius) || !(maxDeviation > 0.0f)) {
        return DefaultSlices;
    }
    for (const int slices : SliceLevels) {
        if (radius * (1.0f - std::cos(Pi / static_cast<float>(slices))) <= maxDeviation) {
            return slices;
        }
    }
    return DefaultSlices;
}

int MeshGeneration::StacksFor(int slices) { return std::max(3, slices * 2 / 3); }

MeshData MeshGeneration::Cube() {
    MeshData m;
    // For each face: its normal and two in-face axes (u, v) with u x v = normal.
    const Vector3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const Vector3 us[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
    for (int f = 0; f < 6; ++f) {
        const Vector3 n = normals[f];
        const Vector3 u = us[f];
        const Vector3 v = Vector3::Cross(n, u);
        const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            m.positions.push_back(n + u * c[0] + v * c[1]);
            m.normals.push_back(n);
            m.uvs.emplace_back((c[0] + 1.0f) * 0.5f, (c[1] + 1.0f) * 0.5f);
        }
        AddTriangle(m, base, base + 1, base + 2);
        AddTriangle(m, base, base + 2, base + 3);
    }
    return m;
}

MeshData MeshGeneration::Sphere(int slices, int stacks) {
    stacks = std::max(stacks, 2);
    std::vector<ProfilePoint> profile;
    for (int i = 0; i <= stacks; ++i) {
        const float phi = Pi * static_cast<float>(i) / static_cast<float>(stacks);
        const float r = (i == 0 || i == stacks) ? 0.0f : std::sin(phi);
        const float y = std::cos(phi);
        profile.push_back({r, y, r, y});
    }
    return Lathe(profile, slices);
}

MeshData MeshGeneration::Capsule(float halfHeight, float radius, int slices, int capStacks) {
    capStacks = std::max(capStacks, 1);
    radius = std::max(radius, 0.0f);
    const float h = std::max(halfHeight - radius, 0.0f);  // half length of the inner segment
    std::vector<ProfilePoint> profile;
    for (int k = 0; k <= capStacks; ++k) {  // top cap, pole to equator
        const float a = 0.5f * Pi * static_cast<float>(k) / static_cast<float>(capStacks);
        const float s = k == 0 ? 0.0f : std::sin(a);
        const float c = k == capStacks ? 0.0f : std::cos(a);
        profile.push_back({radius * s, h + radius * c, s, c});
    }
    for (int k = 0; k <= capStacks; ++k) {  // bottom cap, equator to pole; the gap is the cylinder
        const float a = 0.5f * Pi * static_cast<float>(k) / static_cast<float>(capStacks);
        const float c = k == capStacks ? 0.0f : std::cos(a);
        const float s = k == 0 ? 0.0f : std::sin(a);
        profile.push_back({radius * c, -h - radius * s, c, -s});
    }
    return Lathe(profile, slices);
}

MeshData MeshGeneration::Plane() {
    MeshData m;
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
        m.positions.emplace_back(c[0], 0.0f, c[1]);
        m.normals.emplace_back(0.0f, 1.0f, 0.0f);
        m.uvs.emplace_back((c[0] + 1.0f) * 0.5f, (c[1] + 1.0f) * 0.5f);
    }
    AddTriangle(m, 0, 1, 2);
    AddTriangle(m, 0, 2, 3);
    return m;
}

NCL::Rendering::MeshData NCL::Rendering::MeshGeneration::FromTriangles(const std::vector<Maths::Vector3>& positions,
                                                                       const std::vector<std::uint32_t>& indices) {
    MeshData m;
    m.positions = positions;
    m.indices = indices;
    m.normals.assign(positions.size(), Maths::Vector3());
    m.uvs.assign(positions.size(), Maths::Vector2());
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        const Maths::Vector3& a = positions[indices[i]];
        // The cross product's length is twice the triangle's area: an area-weighted sum.
        const Maths::Vector3 n = Maths::Vector3::Cross(positions[indices[i + 1]] - a, positions[indices[i + 2]] - a);
        for (size_t k = 0; k < 3; ++k) {
            m.normals[indices[i + k]] += n;
        }
    }
    for (Maths::Vector3& n : m.normals) {
        n = n.LengthSquared() > 0.0f ? n.Normalised() : Maths::Vector3(0, 1, 0);
    }
    return m;
}
