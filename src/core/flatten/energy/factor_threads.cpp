#include "core/flatten/energy/factor_threads.h"

#ifdef UNFURL_HAVE_CHOLMOD
#include <omp.h>  // libgomp, which Debian's CHOLMOD links: only its API, no OpenMP code of our own
#endif

namespace unfurl {

void limit_factor_threads() {
#ifdef UNFURL_HAVE_CHOLMOD
  omp_set_dynamic(1);  // a per-thread setting: cheap, so set by every factorisation
#endif
}

}  // namespace unfurl
