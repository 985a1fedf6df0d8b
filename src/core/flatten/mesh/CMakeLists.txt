# Mesh methods: LSCM, ARAP and what they share (triangle frames, the opened grid).
target_sources(unfurl_core PRIVATE lscm.cpp lscm_solver.cpp open_grid.cpp arap.cpp triangle_frame.cpp
                                   vertex_uv_flattening.cpp)

# LSCM's Hermitian system (lscm_solver.h) is factored by CHOLMOD's supernodal Cholesky and the
# local/global Laplacian (energy/local_global.h: ARAP, the energy relaxation) by CHOLMOD's simplicial
# LDL^T when SuiteSparse is found (libsuitesparse-dev, setup.sh), else both by Eigen's
# SimplicialLDLT: the same results up to round-off, CHOLMOD faster at 100k triangles (bench/README.md).
option(UNFURL_USE_CHOLMOD "Factor the mesh solvers' systems with CHOLMOD (SuiteSparse) when it is found" ON)
if(UNFURL_USE_CHOLMOD)
  find_path(UNFURL_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(UNFURL_CHOLMOD_LIBRARY cholmod)
  if(UNFURL_CHOLMOD_INCLUDE_DIR AND UNFURL_CHOLMOD_LIBRARY)
    message(STATUS "Mesh solvers: CHOLMOD (${UNFURL_CHOLMOD_LIBRARY})")
    set_source_files_properties(lscm_solver.cpp ../energy/local_global.cpp ../energy/sparse_psd_solver.cpp ../energy/factor_threads.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/src/core
                                PROPERTIES COMPILE_DEFINITIONS UNFURL_HAVE_CHOLMOD=1)
    target_include_directories(unfurl_core SYSTEM PRIVATE ${UNFURL_CHOLMOD_INCLUDE_DIR})
    # libgomp (which CHOLMOD links) for energy/factor_threads.h: its API only, no -fopenmp.
    target_link_libraries(unfurl_core PRIVATE ${UNFURL_CHOLMOD_LIBRARY} gomp)
  else()
    message(STATUS "Mesh solvers: Eigen SimplicialLDLT (CHOLMOD not found)")
  endif()
endif()
# The flip-free start (Tutte) and the method built on it.
target_sources(unfurl_core PRIVATE tutte_embedding.cpp)
# The length-area energy method (Azariadis and Sapidis 2005, section 5.1).
target_sources(unfurl_core PRIVATE lae.cpp)
target_sources(unfurl_core PRIVATE flip_free.cpp)
# The first seed on meshes (graph, curves, growth, relaxation, piece driver).
target_sources(unfurl_core PRIVATE mesh_graph.cpp shortest_edge_path.cpp free_region_sweep.cpp mesh_curve.cpp fast_marching.cpp mesh_parallels.cpp mesh_growth.cpp mesh_relax.cpp relax_step_bound.cpp
                                   mesh_pieces.cpp)
