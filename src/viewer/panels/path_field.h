#pragma once
/// A text box holding a file path, as the panels ask for files (mesh, image, curves, export).
#include <string>

namespace unfurl::viewer {

/// An ImGui text box labelled `label` showing and editing `path` (up to 1023 bytes); true when Enter
/// was pressed in it.
bool path_field(const char* label, std::string& path);

}  // namespace unfurl::viewer
