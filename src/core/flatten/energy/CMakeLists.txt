# One local/global solver and the energies it minimises.
target_sources(unfurl_core PRIVATE local_global.cpp relax_energy.cpp)
# The length-area energy (Azariadis and Sapidis 2005, eqs. 38-40) and its flip-free L-BFGS.
target_sources(unfurl_core PRIVATE length_area_energy.cpp)
