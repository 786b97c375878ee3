// The one place the UI tests hand ImGui a key (ImGui's key API changed in 1.87: io.KeysDown and
// io.KeyMap are obsolete there, io.AddKeyEvent replaces them). The project builds against 1.86
// (Debian 12's libimgui-dev); moving to a newer ImGui is a change here, not in every test.
#pragma once

#include <imgui.h>

namespace slerpviz::test {

// key: a GLFW key code (panels.hpp's ShortcutKey values are GLFW's), as the window's backend
// gives it. Only the keys the tests press into ImGui's own widgets need to be known to ImGui
// (Enter, for a text field); the shortcuts are read from UiState::pendingKeys.
inline void imguiKey(int glfwKey, bool down) {
    ImGuiIO& io = ImGui::GetIO();
#if IMGUI_VERSION_NUM < 18700
    io.KeyMap[ImGuiKey_Enter] = 257; // GLFW_KEY_ENTER, as ImGui's GLFW backend maps it
    io.KeysDown[glfwKey] = down;
#else
    // Not compiled on the supported 1.86; what the change to a newer ImGui would be.
    if (glfwKey == 257) io.AddKeyEvent(ImGuiKey_Enter, down);
#endif
}

} // namespace slerpviz::test
