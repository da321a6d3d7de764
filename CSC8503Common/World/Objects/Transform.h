#pragma once
#include "Matrix4.h"
#include "Pose.h"
#include "Quaternion.h"
#include "Vector3.h"

namespace NCL::CSC8503 {
    // Told after every change of a Transform's position, orientation or scale (a setter or an
    // assignment). GameObject implements it to keep its world's acceleration structure current.
    class TransformListener {
    public:
        virtual void OnTransformChanged() = 0;

    protected:
        TransformListener() = default;
        TransformListener(const TransformListener&) = default;
        TransformListener& operator=(const TransformListener&) = default;
        ~TransformListener() = default;
    };

    // Where an object is: position, orientation and scale, and the model matrix built from them,
    // Translation(position) * Rotation(orientation) * Scale(scale). There is no parent hierarchy,
    // so "world" and "local" values are the same; the World* names are kept for the tutorial.
    // A Transform is a Pose (position and orientation, what collision tests take) for any call
    // that wants one: `RayOBBIntersection(ray, object->GetTransform(), box, hit)` reads as in
    // the tutorial.
    class Transform {
    public:
        Transform() = default;
        // Copies position, orientation and scale, never the listener: a copy has none, and an
        // assignment keeps the target's listener and tells it of the change.
        Transform(const Transform& other);
        Transform& operator=(const Transform& other);

        // At most one listener, told after each change; nullptr for none. It must outlive the
        // Transform or be reset first.
        void SetListener(TransformListener* l) { listener = l; }

        Transform& SetPosition(const Maths::Vector3& worldPos);
        // The orientation is normalised here, so callers may pass any non-zero quaternion.
        Transform& SetOrientation(const Maths::Quaternion& worldOrientation);
        // Scale affects drawing only; collision volumes have their own sizes (CollisionVolume.h).
        Transform& SetScale(const Maths::Vector3& worldScale);

        const Maths::Vector3& GetPosition() const { return pose.position; }
        const Maths::Vector3& GetWorldPosition() const { return pose.position; }
        const Maths::Quaternion& GetOrientation() const { return pose.orientation; }
        const Maths::Quaternion& GetWorldOrientation() const { return pose.orientation; }
        const Pose& GetPose() const { return pose; }
        operator const Pose&() const { return pose; }  // NOLINT(google-explicit-constructor): see above
        const Maths::Vector3& GetScale() const { return scale; }
        const Maths::Matrix4& GetMatrix() const { return matrix; }

        // The object's axes in world space, unit length: right = +X, up = +Y, forward = -Z of the
        // orientation. For a positive scale these are the model matrix's columns normalised, as
        // the tutorial reads them (BuildRayFromModelMatrix does exactly that); taking them from the
        // orientation keeps them right for zero or negative scale too. The tutorial's text reads
        // forward from the third ROW, which is the inverse rotation; for M * v matrices it is the
        // third COLUMN.
        Maths::Vector3 GetRight() const;
        Maths::Vector3 GetUp() const;
        Maths::Vector3 GetForward() const;

    protected:
        void UpdateMatrix();  // rebuilds the matrix and tells the listener

        Pose pose;
        Maths::Vector3 scale{1.0f, 1.0f, 1.0f};
        Maths::Matrix4 matrix;
        TransformListener* listener = nullptr;
    };
}
