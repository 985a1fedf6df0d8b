#include "keep_libraries_loaded.h"

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>
#endif

namespace unfurl::viewer {

void keep_libraries_loaded() {
#if defined(__SANITIZE_ADDRESS__)
  dl_iterate_phdr(
      [](struct dl_phdr_info* info, size_t, void*) {
        if (info->dlpi_name && info->dlpi_name[0] != '\0') {
          // RTLD_NOLOAD: only takes a reference to what is already there; never loads anything.
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        }
        return 0;
      },
      nullptr);
#endif
}

}  // namespace unfurl::viewer
