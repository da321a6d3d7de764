#pragma once
// Ray hits written apart from the engine's ray code, as oracles for tests: plain formulas (sphere
// quadratic, box slabs in the box's own axes, an upright capsule as a cylinder quadratic and two
// cap spheres) in double precision on the poses and volumes of a world's objects, brute force
// over every object; camera and mouse rays through GLM (glm::perspective, glm::unProject).
// Shares nothing with CSC8503Common's Collision or World ray functions.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "SphereVolume.h"

namespace PlainHits {
    using NCL::Maths::Quaternion;
    using NCL::Maths::Vector3;
    using NCL::CSC8503::AABBVolume;
    using NCL::CSC8503::CapsuleVolume;
    using NCL::CSC8503::CollisionVolume;
    using NCL::CSC8503::GameObject;
    using NCL::CSC8503::GameWorld;
    using NCL::CSC8503::OBBVolume;
    using NCL::CSC8503::SphereVolume;

    struct GRay {
        glm::dvec3 origin, dir;  // dir unit length
    };

    inline glm::dvec3 G(const Vector3& v) { return {v.x, v.y, v.z}; }

    // The tutorial's camera as GLM: view = Rx(-pitch) Ry(-yaw) T(-position).
    inline glm::dmat4 View(const Vector3& position, double pitch, double yaw) {
        glm::dmat4 v = glm::rotate(glm::dmat4(1.0), glm::radians(-pitch), glm::dvec3(1, 0, 0));
        v = glm::rotate(v, glm::radians(-yaw), glm::dvec3(0, 1, 0));
        return glm::translate(v, -G(position));
    }

    // Pixel (px, py) of a 640 x 360 window (top-left origin): through its centre, from the near
    // plane (window depth 0) towards the far plane (depth 1). fov 45, near 0.1, far 500
    // (TutorialGame::InitCamera).
    inline GRay MouseRay(const glm::dmat4& view, int px, int py) {
        const glm::dmat4 proj = glm::perspective(glm::radians(45.0), 640.0 / 360.0, 0.1, 500.0);
        const glm::dvec4 viewport(0, 0, 640, 360);
        const double wx = px + 0.5, wy = 360.0 - (py + 0.5);  // GLM's window origin is bottom-left
        const glm::dvec3 n = glm::unProject(glm::dvec3(wx, wy, 0.0), view, proj, viewport);
        const glm::dvec3 f = glm::unProject(glm::dvec3(wx, wy, 1.0), view, proj, viewport);
        return {n, glm::normalize(f - n)};
    }

    // Smallest t >= 0 with |o + t d - c| = r; none when the ray starts inside (the rule every
    // script case obeys: no ray of theirs starts inside what it hits).
    inline std::optional<double> Sphere(const GRay& r, const glm::dvec3& c, double radius) {
        const glm::dvec3 m = r.origin - c;
        const double b = glm::dot(m, r.dir), cc = glm::dot(m, m) - radius * radius;
        if (cc < 0.0) return std::nullopt;
        const double disc = b * b - cc;
        if (disc < 0.0 || -b - std::sqrt(disc) < 0.0) return std::nullopt;
        return -b - std::sqrt(disc);
    }

    // Slabs of the box |p - c| <= h in the box's own axes (rows of `toLocal`).
    inline std::optional<double> Box(const GRay& r, const glm::dvec3& c, const glm::dvec3& h, const glm::dmat3& toLocal) {
        const glm::dvec3 o = toLocal * (r.origin - c), d = toLocal * r.dir;
        double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 3; ++i) {
            if (d[i] == 0.0) {
                if (std::abs(o[i]) > h[i]) return std::nullopt;
                continue;
            }
            double a = (-h[i] - o[i]) / d[i], b = (h[i] - o[i]) / d[i];
            if (a > b) std::swap(a, b);
            t0 = std::max(t0, a), t1 = std::min(t1, b);
        }
        if (t0 > t1 || t0 <= 0.0) return std::nullopt;
        return t0;
    }

    // Upright capsule: points within radius of the segment c +- (0, h, 0).
    inline std::optional<double> Capsule(const GRay& r, const glm::dvec3& c, double h, double radius) {
        std::optional<double> best;
        auto keep = [&](std::optional<double> t) {
            if (t && (!best || *t < *best)) best = t;
        };
        const glm::dvec3 o = r.origin - c;
        const double a = r.dir.x * r.dir.x + r.dir.z * r.dir.z;
        const double b = o.x * r.dir.x + o.z * r.dir.z, cc = o.x * o.x + o.z * o.z - radius * radius;
        if (a > 0.0 && b * b - a * cc >= 0.0) {
            const double t = (-b - std::sqrt(b * b - a * cc)) / a;
            if (t >= 0.0 && std::abs(o.y + t * r.dir.y) <= h) keep(t);
        }
        keep(Sphere(r, c + glm::dvec3(0, h, 0), radius));
        keep(Sphere(r, c - glm::dvec3(0, h, 0), radius));
        return best;
    }

    struct Hit {
        std::string name;
        double t = std::numeric_limits<double>::infinity();
    };

    // The nearest object by the formulas above; `skip` names objects left out (a mask or the
    // sight ray's own object). The torus mesh (beyond the grid at (-14, 8, 24)) is left out: no
    // case's ray passes near it.
    inline Hit Nearest(const GameWorld& world, const GRay& r, bool (*skip)(const GameObject&, const std::string&),
                const std::string& arg) {
        Hit best;
        for (const auto& object : world.GetObjects()) {
            const GameObject& o = *object;
            if (!o.IsActive() || !o.GetBoundingVolume() || (skip && skip(o, arg))) continue;
            const glm::dvec3 c = G(o.GetTransform().GetPosition());
            const CollisionVolume* v = o.GetBoundingVolume();
            std::optional<double> t;
            if (auto s = dynamic_cast<const SphereVolume*>(v)) {
                t = Sphere(r, c, s->GetRadius());
            } else if (auto b = dynamic_cast<const AABBVolume*>(v)) {
                t = Box(r, c, G(b->GetHalfDimensions()), glm::dmat3(1.0));
            } else if (auto ob = dynamic_cast<const OBBVolume*>(v)) {
                const Quaternion q = o.GetTransform().GetOrientation();
                const glm::dmat3 rot = glm::mat3_cast(glm::dquat(q.w, q.x, q.y, q.z));
                t = Box(r, c, G(ob->GetHalfDimensions()), glm::transpose(rot));
            } else if (auto cap = dynamic_cast<const CapsuleVolume*>(v)) {
                t = Capsule(r, c, cap->GetHalfHeight() - cap->GetRadius(), cap->GetRadius());
            }
            if (t && *t < best.t) best = {o.GetName(), *t};
        }
        return best;
    }

}
