#include "GameObject.h"

using namespace NCL::CSC8503;

GameObject::GameObject(std::string objectName) : name(std::move(objectName)) {
    transform.SetListener(this);
}

GameObject::~GameObject() = default;
