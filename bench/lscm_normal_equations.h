#pragma once
/// The LSCM solve before lscm_solver.h (normal equations of the least-squares form, Eigen
/// SimplicialLDLT), kept as the baseline of bench_mesh_solvers.cpp: the result of lscm_solve up to
/// solver round-off. Checks, pieces, pins and scaling are the library's (LscmSolver::unfactored,
/// lscm_result).
#include "core/flatten/mesh/lscm.h"

namespace unfurl {

LscmResult lscm_solve_normal_equations(const TriMesh& mesh);

}  // namespace unfurl
