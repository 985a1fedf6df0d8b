# One local/global solver and the energies it minimises.
target_sources(unfurl_core PRIVATE local_global.cpp relax_energy.cpp)
# The step bound that keeps a line search over flat coordinates free of flips.
target_sources(unfurl_core PRIVATE flip_free_step.cpp symmetric_dirichlet.cpp)
