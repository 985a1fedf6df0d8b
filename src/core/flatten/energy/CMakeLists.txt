# One local/global solver and the energies it minimises.
target_sources(unfurl_core PRIVATE local_global.cpp relax_energy.cpp)
# The step bound that keeps a line search over flat coordinates free of flips.
target_sources(unfurl_core PRIVATE flip_free_step.cpp)
# The length-area energy (Azariadis and Sapidis 2005, eqs. 38-40) and its flip-free L-BFGS.
target_sources(unfurl_core PRIVATE length_area_energy.cpp fold_barrier.cpp flip_free_lbfgs.cpp)
# Damped Newton without flips, its sparse positive definite factor, and LAE's Gauss-Newton matrix.
target_sources(unfurl_core PRIVATE sparse_psd_solver.cpp factor_threads.cpp flip_free_newton.cpp length_area_hessian.cpp)
target_sources(unfurl_core PRIVATE symmetric_dirichlet.cpp)
