#pragma once
// GLFW key codes and modifier bits to the controller's keys.
#include "viewer/core/controller.h"

namespace squashpose::viewer {

Key keyFromGlfw(int glfwKey);
Modifiers modifiersFromGlfw(int glfwMods);

}  // namespace squashpose::viewer
