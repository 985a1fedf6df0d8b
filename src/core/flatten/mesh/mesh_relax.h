#pragma once
/// The convergent relaxation of a mesh piece: the energy of energy/relax_energy.h in mesh form,
/// minimised by the one local/global solver (energy/local_global.h). For every vertex i of the piece
/// and every neighbour k of it along an edge of the piece, e_ik is M_k projected onto the tangent
/// plane at M_i (the vertex normal) and dilated back to the chord length d(M_i, M_k) (steps 1-2 of the
/// angle preserver, Bennis et al. 1991, section 3.3), in an orthonormal frame of that plane:
///
///   E(P) = min over R_i in SO(2) of  sum_i sum_{k in N(i)} | (P_k - P_i) - R_i e_ik |^2 / d(M_i, M_k)^2.
///
/// On a triangulated grid N(i) holds the diagonals as well as the four grid neighbours of the grid
/// form. E = 0 iff the piece is developed exactly. One vertex (the middle of the initial curve) is
/// pinned.
#include "core/flatten/grid/relax.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/flatten/mesh/mesh_piece.h"

namespace unfurl {

/// E(P) above for the piece's current points.
double mesh_relax_energy(const MeshGraph& g, const MeshPiece& piece);

/// Relaxes piece.P by local/global minimisation of E (opts.energy_tolerance, opts.max_iterations;
/// the centroid rule of section 4.2 is a grid stencil and has no mesh form: InvalidInput when
/// opts.relaxation is Centroid). The relaxed points are kept only when the piece stays flip-free and
/// free of self-overlap (check_flattening); otherwise the development is returned with a note.
/// Sets iterations and converged.
MeshPiece relax_mesh_piece(const MeshGraph& g, const MeshPiece& piece, const RelaxOptions& opts = {});

}  // namespace unfurl
