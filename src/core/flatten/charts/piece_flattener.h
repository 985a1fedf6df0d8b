#pragma once
/// The one-piece mesh flattener that automatic pieces (auto_pieces.h) call on each chart: any method
/// that maps a topological disc to the plane (LSCM, ARAP, a flip-free or length-area method) plugs
/// in as one function.
#include <functional>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// What a one-piece flattener returns for a disc mesh.
struct PieceUv {
  MatrixX2d uv;           ///< #V x 2, mm (a distance- or area-matched scale), one flat point per vertex
  int iterations = 0;     ///< iterative methods: iterations done
  bool converged = true;  ///< iterative methods: stopping rule met
};

/// Flattens one disc (a connected, manifold, consistently oriented mesh with one boundary loop).
/// May throw InvalidInput or SolverError: the caller then splits the piece.
using PieceFlattener = std::function<PieceUv(const TriMesh&)>;

}  // namespace unfurl
