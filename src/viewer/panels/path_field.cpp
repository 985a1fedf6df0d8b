#include "path_field.h"

#include <imgui.h>

#include <array>
#include <cstring>

namespace unfurl::viewer {

bool path_field(const char* label, std::string& path) {
  std::array<char, 1024> buf{};
  std::strncpy(buf.data(), path.c_str(), buf.size() - 1);
  const bool enter = ImGui::InputText(label, buf.data(), buf.size(), ImGuiInputTextFlags_EnterReturnsTrue);
  path = buf.data();
  return enter;
}

}  // namespace unfurl::viewer
