#pragma once
/// The threads of CHOLMOD's supernodal factorisation.

namespace unfurl {

/// Lets the OpenMP runtime give CHOLMOD's supernodal factorisation no more threads than the CPUs this
/// process may run on, less their load (OpenMP's dynamic adjustment, for the calling thread). Debian's
/// CHOLMOD asks for 4 threads in every parallel loop whatever the machine; on one core (or two busy
/// ones) the extra threads only wait and spin: the 8k-vertex head scan's flip-free map took 0.64-0.77
/// CPU s with them and 0.45-0.49 s without, pinned to one core (bench/README.md, "The 8k-vertex head
/// scan against SLIM"). Call it on the thread that factors, before the factorisation; without CHOLMOD
/// it does nothing.
void limit_factor_threads();

}  // namespace unfurl
