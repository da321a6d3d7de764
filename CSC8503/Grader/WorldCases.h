#pragma once
// A small world for GameWorld::Raycast checks: objects in list order, described in words, the
// oracle's nearest hit over them, and one cast through the student's Exercise::GameWorld.
#include "CheckFormat.h"

#include "GameObject.h"
#include "Layers.h"

#include <memory>
#include <optional>
#include <vector>

namespace NCL::CSC8503::Grader {
    class Scene {
    public:
        void Sphere(const std::string& name, const Maths::Vector3& at, float radius, int layer = 0);
        void Box(const std::string& name, const Maths::Vector3& at, const Maths::Vector3& half);
        void Turned(const std::string& name, const Maths::Vector3& at, const Maths::Vector3& half,
                    const Oracle::Vec3& axis, double degrees);
        void Empty(const std::string& name, const Maths::Vector3& at);  // no volume

        struct Answer {
            const GameObject* object = nullptr;  // nullptr: no hit
            Oracle::Hit hit;
        };
        // The oracle's nearest hit over the objects whose layer is in `mask` (first in the list on
        // a tie).
        Answer Expected(const Ray& r, LayerMask mask = AllLayers) const;

        // Casts through an Exercise::GameWorld of the objects (Raycast, or the layer-mask overload
        // when `mask` is given) on a Sentinel() collision and compares node, distance and point.
        bool Cast(CheckContext& ctx, const std::string& name, Ray r, bool closest, const Answer& want,
                  std::optional<LayerMask> mask = std::nullopt, const std::string& note = "") const;

        Scene() = default;
        Scene(Scene&&) = default;

    private:
        std::vector<std::unique_ptr<GameObject>> objects;
        std::string text;  // the objects in words, one line each
    };
}
