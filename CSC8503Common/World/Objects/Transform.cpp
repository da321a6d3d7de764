#include "Transform.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;

Transform::Transform(const Transform& other)
    : pose(other.pose), scale(other.scale), matrix(other.matrix) {}

Transform& Transform::operator=(const Transform& other) {
    if (this != &other) {
        pose = other.pose;
        scale = other.scale;
        matrix = other.matrix;
        if (listener) {
            listener->OnTransformChanged();
        }
    }
    return *this;
}

Transform& Transform::SetPosition(const Vector3& worldPos) {
    pose.position = worldPos;
    UpdateMatrix();
    return *this;
}

Transform& Transform::SetOrientation(const Quaternion& worldOrientation) {
    pose.orientation = worldOrientation.Normalised();
    UpdateMatrix();
    return *this;
}

Transform& Transform::SetScale(const Vector3& worldScale) {
    scale = worldScale;
    UpdateMatrix();
    return *this;
}

void Transform::UpdateMatrix() {
    matrix = Matrix4::Translation(pose.position) * Matrix4(pose.orientation) * Matrix4::Scale(scale);
    if (listener) {
        listener->OnTransformChanged();
    }
}

Vector3 Transform::GetRight() const { return pose.orientation * Vector3(1, 0, 0); }
Vector3 Transform::GetUp() const { return pose.orientation * Vector3(0, 1, 0); }
Vector3 Transform::GetForward() const { return pose.orientation * Vector3(0, 0, -1); }
