# Mesh methods: LSCM, ARAP and what they share (triangle frames, the opened grid).
target_sources(unfurl_core PRIVATE lscm.cpp lscm_solver.cpp open_grid.cpp arap.cpp triangle_frame.cpp
                                   vertex_uv_flattening.cpp)

# LSCM's Hermitian system (lscm_solver.h) is factored by CHOLMOD's supernodal Cholesky when
# SuiteSparse is found (libsuitesparse-dev, setup.sh), else by Eigen's SimplicialLDLT: the same
# minimiser up to round-off, CHOLMOD about twice as fast at 100k triangles (bench/README.md).
option(UNFURL_USE_CHOLMOD "Factor the LSCM system with CHOLMOD (SuiteSparse) when it is found" ON)
if(UNFURL_USE_CHOLMOD)
  find_path(UNFURL_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(UNFURL_CHOLMOD_LIBRARY cholmod)
  if(UNFURL_CHOLMOD_INCLUDE_DIR AND UNFURL_CHOLMOD_LIBRARY)
    message(STATUS "LSCM factorisation: CHOLMOD (${UNFURL_CHOLMOD_LIBRARY})")
    set_source_files_properties(lscm_solver.cpp PROPERTIES COMPILE_DEFINITIONS UNFURL_HAVE_CHOLMOD=1)
    target_include_directories(unfurl_core SYSTEM PRIVATE ${UNFURL_CHOLMOD_INCLUDE_DIR})
    target_link_libraries(unfurl_core PRIVATE ${UNFURL_CHOLMOD_LIBRARY})
  else()
    message(STATUS "LSCM factorisation: Eigen SimplicialLDLT (CHOLMOD not found)")
  endif()
endif()
