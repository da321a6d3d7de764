// GameWorld::Raycast's closest mode (required) and the layer mask (Further Work 1). The oracle
// tests every object itself and keeps the nearest (the first in the list on a tie).
#include "Sections.h"
#include "ShapeCases.h"
#include "WorldCases.h"

#include "ExerciseGameWorld.h"

namespace NCL::CSC8503::Grader {
    using Maths::Vector3;

    void Scene::Sphere(const std::string& name, const Vector3& at, float radius, int layer) {
        auto o = std::make_unique<GameObject>(name);
        o->GetTransform().SetPosition(at);
        o->SetBoundingVolume(std::make_unique<SphereVolume>(radius));
        o->SetLayer(layer);
        objects.push_back(std::move(o));
        text += "\n  [" + std::to_string(objects.size() - 1) + "] '" + name + "' " + SphereText(at, radius) +
                ", layer " + std::to_string(layer);
    }
    void Scene::Box(const std::string& name, const Vector3& at, const Vector3& half) {
        auto o = std::make_unique<GameObject>(name);
        o->GetTransform().SetPosition(at);
        o->SetBoundingVolume(std::make_unique<AABBVolume>(half));
        objects.push_back(std::move(o));
        text += "\n  [" + std::to_string(objects.size() - 1) + "] '" + name + "' " + BoxText("AABB", at, half);
    }
    void Scene::Turned(const std::string& name, const Vector3& at, const Vector3& half, const Oracle::Vec3& axis,
                       double degrees) {
        auto o = std::make_unique<GameObject>(name);
        o->GetTransform().SetPosition(at).SetOrientation(MakeRotation(axis, degrees));
        o->SetBoundingVolume(std::make_unique<OBBVolume>(half));
        text += "\n  [" + std::to_string(objects.size()) + "] '" + name + "' " +
                OBBText(at, half, axis, degrees, o->GetTransform().GetWorldOrientation());
        objects.push_back(std::move(o));
    }
    void Scene::Empty(const std::string& name, const Vector3& at) {
        auto o = std::make_unique<GameObject>(name);
        o->GetTransform().SetPosition(at);
        objects.push_back(std::move(o));
        text += "\n  [" + std::to_string(objects.size() - 1) + "] '" + name + "' at " + Vec(at) + ", no volume";
    }

    Scene::Answer Scene::Expected(const Ray& r, LayerMask mask) const {
        Answer best;
        for (const auto& o : objects) {
            const CollisionVolume* v = o->GetBoundingVolume();
            if (!v || !(LayerBit(o->GetLayer()) & mask)) continue;
            const Transform& t = o->GetTransform();
            const Oracle::Vec3 at = ToOracle(t.GetWorldPosition());
            Oracle::Hit h;
            if (v->type == VolumeType::Sphere) {
                h = Oracle::Sphere(ToOracle(r), at, static_cast<const SphereVolume*>(v)->GetRadius());
            } else if (v->type == VolumeType::AABB) {
                h = Oracle::Box(ToOracle(r), at, ToOracle(static_cast<const AABBVolume*>(v)->GetHalfDimensions()));
            } else if (v->type == VolumeType::OBB) {
                h = Oracle::OrientedBox(ToOracle(r), at, ToOracle(t.GetWorldOrientation()),
                                        ToOracle(static_cast<const OBBVolume*>(v)->GetHalfDimensions()));
            }
            if (h.hit && (!best.object || h.t < best.hit.t)) {
                best.object = o.get();
                best.hit = h;
            }
        }
        return best;
    }

    bool Scene::Cast(CheckContext& ctx, const std::string& name, Ray r, bool closest, const Answer& want,
                     std::optional<LayerMask> mask, const std::string& note) const {
        Exercise::GameWorld world;
        for (const auto& o : objects) world.AddGameObject(o.get());
        RayCollision c = Sentinel();
        const RayCollision before = c;
        const Ray cast = r;
        bool got;
        if (mask) {
            ctx.Calling("GameWorld::Raycast (with a layer mask)");
            got = world.Raycast(r, c, closest, *mask);
        } else {
            ctx.Calling("GameWorld::Raycast");
            got = world.Raycast(r, c, closest);
        }
        auto nameOf = [&](const void* node) -> std::string {
            for (const auto& o : objects) {
                if (o.get() == node) return "'" + o->GetName() + "'";
            }
            return node == before.node ? "unchanged" : "not an object of the world";
        };
        bool ok;
        std::string expected;
        if (want.object) {
            const double tol = DistanceTolerance(want.hit.t);
            ok = got && c.node == want.object && Near(c.rayDistance, want.hit.t, tol) && Near(c.collidedAt, want.hit.point, tol);
            expected = "returns true, node '" + want.object->GetName() + "', rayDistance " + Num(want.hit.t) +
                       ", collidedAt " + Vec(want.hit.point);
        } else {
            ok = !got && SameBits(c, before);
            expected = "no hit: returns false and leaves the RayCollision as it was";
        }
        if (ok) return true;
        std::string gotText = std::string(got ? "true" : "false") + ", node " + nameOf(c.node) + ", rayDistance " +
                              Num(c.rayDistance) + ", collidedAt " + Vec(c.collidedAt);
        if (!got && SameBits(c, before)) gotText = "false, the RayCollision as it was";
        std::string how = std::string(closest ? "closestObject = true" : "closestObject = false") +
                          (mask ? ", layerMask " + std::to_string(*mask) : "");
        return ctx.Fail({name, RayText(cast) + " (" + how + ")", "a world of " + std::to_string(objects.size()) +
                         " objects, in this order:" + text, expected, gotText, note});
    }

    namespace {
        const Vector3 Origin(0, 0, 0);
        const Vector3 Forward(0, 0, -1);

        SectionDef World() {
            SectionDef s{"world", "GameWorld::Raycast, closest mode (Main File)", SectionKind::Required,
                         "GameWorld::Raycast (uses RayIntersection)",
                         "Every object tested; with closestObject true the nearest hit wins, whatever the order "
                         "of the objects.", {}};
            s.checks.push_back({"closest", "the nearest of several hits, not the first in the list", [](CheckContext& ctx) {
                Scene w;
                w.Sphere("far", Vector3(0, 0, -30), 1);
                w.Sphere("near", Vector3(0, 0, -10), 1);
                w.Sphere("middle", Vector3(0, 0, -20), 1);
                const Ray r(Origin, Forward);
                w.Cast(ctx, "three spheres on the ray, the nearest second in the list", r, true, w.Expected(r));
            }});
            s.checks.push_back({"mixed", "the nearest among spheres, AABBs and OBBs", [](CheckContext& ctx) {
                Scene w;
                w.Box("crate", Vector3(0.2f, 0, -10), Vector3(1, 1, 1));
                w.Turned("plank", Vector3(0, 0.1f, -14), Vector3(2, 0.5f, 0.5f), {0, 1, 0}, 30);
                w.Sphere("ball", Vector3(0, -0.2f, -6), 1);
                const Ray r(Origin, Forward);
                if (!w.Cast(ctx, "an AABB, an OBB and a sphere on the ray", r, true, w.Expected(r))) return;
                const Ray r2(Vector3(0, 0, -8), Forward);
                w.Cast(ctx, "the same world, from between the ball and the crate", r2, true, w.Expected(r2));
            }});
            s.checks.push_back({"no-volume", "objects without a volume are skipped", [](CheckContext& ctx) {
                Scene w;
                w.Empty("marker", Vector3(0, 0, -5));
                w.Sphere("ball", Vector3(0, 0, -10), 1);
                const Ray r(Origin, Forward);
                w.Cast(ctx, "an object without a volume before a sphere", r, true, w.Expected(r));
            }});
            s.checks.push_back({"behind", "an object behind the ray is not the nearest", [](CheckContext& ctx) {
                Scene w;
                // A thin box just behind the origin: its faces are at t = -0.35 and -0.85.
                w.Box("behind", Vector3(0, 0, 0.6f), Vector3(1, 1, 0.25f));
                w.Sphere("ahead", Vector3(0, 0, -10), 1);
                const Ray r(Origin, Forward);
                w.Cast(ctx, "a box behind the origin, a sphere ahead", r, true, w.Expected(r));
            }});
            s.checks.push_back({"miss", "a ray that hits nothing returns false and leaves the collision", [](CheckContext& ctx) {
                Scene w;
                w.Sphere("left", Vector3(-5, 0, -10), 1);
                w.Box("right", Vector3(5, 0, -10), Vector3(1, 1, 1));
                const Ray hit(Origin, Vector3(-5, 0, -10));
                if (!w.Cast(ctx, "towards the left sphere", hit, true, w.Expected(hit))) return;
                const Ray miss(Origin, Forward);
                w.Cast(ctx, "between the objects", miss, true, w.Expected(miss));
            }});
            return s;
        }

        SectionDef Layers() {
            SectionDef s{"layers", "Further Work 1: collision layers", SectionKind::FurtherWork,
                         "GameWorld::Raycast(r, collision, closestObject, layerMask)",
                         "Only objects whose layer's bit is in the mask are tested: LayerBit(o->GetLayer()) & "
                         "layerMask.", {}};
            auto three = [] {
                Scene w;
                w.Sphere("near", Vector3(0, 0, -10), 1, 1);
                w.Sphere("middle", Vector3(0, 0, -20), 1, 2);
                w.Sphere("far", Vector3(0, 0, -30), 1, 3);
                return w;
            };
            s.checks.push_back({"leave-out", "a mask without a layer skips that layer's objects", [three](CheckContext& ctx) {
                const Scene w = three();
                const Ray r(Origin, Forward);
                const LayerMask m = AllLayers & ~LayerBit(1);
                w.Cast(ctx, "every layer but 1", r, true, w.Expected(r, m), m);
            }});
            s.checks.push_back({"only", "a mask of one layer tests only that layer", [three](CheckContext& ctx) {
                const Scene w = three();
                const Ray r(Origin, Forward);
                w.Cast(ctx, "layer 3 only", r, true, w.Expected(r, LayerBit(3)), LayerBit(3));
            }});
            s.checks.push_back({"empty", "an empty mask hits nothing", [three](CheckContext& ctx) {
                const Scene w = three();
                const Ray r(Origin, Forward);
                if (!w.Cast(ctx, "every layer", r, true, w.Expected(r, AllLayers), AllLayers)) return;
                w.Cast(ctx, "mask 0", r, true, w.Expected(r, 0), LayerMask(0));
            }});
            s.checks.push_back({"first-hit", "the first-hit mode keeps to the mask too", [three](CheckContext& ctx) {
                const Scene w = three();
                const Ray r(Origin, Forward);
                w.Cast(ctx, "layer 2 only, closestObject = false", r, false, w.Expected(r, LayerBit(2)), LayerBit(2));
            }});
            return s;
        }
    }

    std::vector<SectionDef> WorldSections() { return {World(), Layers()}; }
}
