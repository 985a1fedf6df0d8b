# One local/global solver and the energies it minimises.
target_sources(unfurl_core PRIVATE local_global.cpp relax_energy.cpp)
