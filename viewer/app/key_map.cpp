#include "viewer/app/key_map.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace squashpose::viewer {

Key keyFromGlfw(int k) {
  switch (k) {
    case GLFW_KEY_A:
      return Key::A;
    case GLFW_KEY_B:
      return Key::B;
    case GLFW_KEY_F:
      return Key::F;
    case GLFW_KEY_G:
      return Key::G;
    case GLFW_KEY_I:
      return Key::I;
    case GLFW_KEY_N:
      return Key::N;
    case GLFW_KEY_O:
      return Key::O;
    case GLFW_KEY_R:
      return Key::R;
    case GLFW_KEY_S:
      return Key::S;
    case GLFW_KEY_W:
      return Key::W;
    case GLFW_KEY_X:
      return Key::X;
    case GLFW_KEY_Y:
      return Key::Y;
    case GLFW_KEY_Z:
      return Key::Z;
    case GLFW_KEY_SPACE:
      return Key::Space;
    case GLFW_KEY_LEFT:
      return Key::Left;
    case GLFW_KEY_RIGHT:
      return Key::Right;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER:
      return Key::Enter;
    case GLFW_KEY_ESCAPE:
      return Key::Escape;
    case GLFW_KEY_DELETE:
      return Key::Delete;
    case GLFW_KEY_BACKSPACE:
      return Key::Backspace;
    case GLFW_KEY_HOME:
      return Key::Home;
    default:
      return Key::Other;
  }
}

Modifiers modifiersFromGlfw(int m) {
  Modifiers out;
  out.shift = (m & GLFW_MOD_SHIFT) != 0;
  out.ctrl = (m & GLFW_MOD_CONTROL) != 0;
  out.alt = (m & GLFW_MOD_ALT) != 0;
  return out;
}

}  // namespace squashpose::viewer
