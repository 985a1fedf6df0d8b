#pragma once
/// Sanitizer-build support: keep the shared libraries loaded so far resident until exit.
/// GLFW and ImGui's GL loader dlclose libGL and, through libglvnd, the Mesa driver at shutdown;
/// LeakSanitizer then cannot symbolise the allocations those libraries keep until exit, and
/// src/sanitizer/lsan_suppressions.cpp (which suppresses by library name) cannot match them.

namespace unfurl::viewer {

/// With AddressSanitizer (GCC's __SANITIZE_ADDRESS__): marks every loaded shared object
/// RTLD_NODELETE so that it is never unloaded. Otherwise does nothing.
void keep_libraries_loaded();

}  // namespace unfurl::viewer
