#include "GameObject.h"

#include "WorldBVH.h"

using namespace NCL::CSC8503;

GameObject::GameObject(std::string objectName) : name(std::move(objectName)) {
    transform.SetListener(this);
}

void GameObject::NotifyBoundsChanged() {
    if (accelOwner) {
        accelOwner->MarkDirty(*this);
    }
}

void GameObject::NotifyFiltersChanged() {
    if (accelOwner) {
        accelOwner->RefreshFilters(*this);
    }
}

GameObject::~GameObject() = default;
