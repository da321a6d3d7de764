#pragma once
#include "CollisionVolume.h"
#include "Layers.h"
#include "Vector4.h"
#include "Transform.h"

#include <cstdint>
#include <memory>
#include <string>

namespace NCL::CSC8503 {
    class GameObject;

    // Told of the changes of a GameObject that a world's queries depend on. GameWorld implements
    // it for the objects it owns and forwards each call to its acceleration structure, which
    // keeps its own bookkeeping (the object never names it).
    class GameObjectObserver {
    public:
        // The Transform or the volume changed: the world bounds may have moved.
        virtual void OnBoundsChanged(GameObject& o) = 0;
        // The active flag, the layer or the world ID changed.
        virtual void OnFiltersChanged(GameObject& o) = 0;

    protected:
        GameObjectObserver() = default;
        GameObjectObserver(const GameObjectObserver&) = default;
        GameObjectObserver& operator=(const GameObjectObserver&) = default;
        ~GameObjectObserver() = default;
    };

    // A thing in the world: a name, a Transform, an optional collision volume that it owns, a
    // colour for drawing, a layer for queries, an active flag and the ID its GameWorld gave it.
    //
    // Changes that can move the object's world bounds (the Transform's setters and assignment,
    // SetBoundingVolume) tell the observer (the world it is in), which refits its ray
    // acceleration structure before the next query. Changes of the values the queries filter on
    // (SetActive, SetLayer, SetWorldID) tell it too, and it updates its copies of them at once.
    class GameObject : private TransformListener {
    public:
        explicit GameObject(std::string name = "");
        virtual ~GameObject();
        GameObject(const GameObject&) = delete;
        GameObject& operator=(const GameObject&) = delete;

        // Takes ownership; nullptr removes the volume (the object can then not be hit).
        void SetBoundingVolume(std::unique_ptr<CollisionVolume> vol) {
            boundingVolume = std::move(vol);
            NotifyBoundsChanged();
        }
        // Tutorial form: takes ownership of `vol` (allocated with new).
        void SetBoundingVolume(CollisionVolume* vol) {
            boundingVolume.reset(vol);
            NotifyBoundsChanged();
        }
        const CollisionVolume* GetBoundingVolume() const { return boundingVolume.get(); }

        Transform& GetTransform() { return transform; }
        const Transform& GetTransform() const { return transform; }
        const Transform& GetConstTransform() const { return transform; }

        const std::string& GetName() const { return name; }
        void SetName(std::string n) { name = std::move(n); }

        // Inactive objects are skipped by every query (and by the renderer).
        bool IsActive() const { return isActive; }
        void SetActive(bool active) {
            isActive = active;
            NotifyFiltersChanged();
        }

        // Layer index in [0, 31] (Layers.h); out-of-range values are clamped into it.
        int GetLayer() const { return layer; }
        void SetLayer(int l) {
            layer = l < 0 ? 0 : (l >= MaxLayers ? MaxLayers - 1 : l);
            NotifyFiltersChanged();
        }

        // RGBA in [0, 1], used by the renderer. Default white.
        const Maths::Vector4& GetColour() const { return colour; }
        void SetColour(const Maths::Vector4& c) { colour = c; }

        // The ID given by GameWorld::AddGameObject (unique in that world, increasing with each
        // addition, never reused); -1 while the object is in no world.
        int GetWorldID() const { return worldID; }
        void SetWorldID(int id) {
            worldID = id;
            NotifyFiltersChanged();
        }

        // The world that owns the object sets these when it adds it and clears them when it
        // removes it: the observer told of changes, and a small dense index in that world (reused
        // after removal) under which the world's structures keep their bookkeeping.
        void SetObserver(GameObjectObserver* o, uint32_t handle) {
            observer = o;
            worldHandle = handle;
        }
        uint32_t GetWorldHandle() const { return worldHandle; }

    protected:
        // Tell the observer (if any) that the bounds may have changed, or the filtered values.
        void NotifyBoundsChanged() {
            if (observer) {
                observer->OnBoundsChanged(*this);
            }
        }
        void NotifyFiltersChanged() {
            if (observer) {
                observer->OnFiltersChanged(*this);
            }
        }

        Transform transform;
        std::unique_ptr<CollisionVolume> boundingVolume;
        std::string name;
        Maths::Vector4 colour{1.0f, 1.0f, 1.0f, 1.0f};
        int worldID = -1;
        int layer = Layer::Default;
        bool isActive = true;

    private:
        void OnTransformChanged() override { NotifyBoundsChanged(); }

        GameObjectObserver* observer = nullptr;
        uint32_t worldHandle = 0;
    };
}
