#pragma once
/// One flattened piece of a triangle mesh grown by the first seed's methods on meshes (Bennis et al.
/// 1991, sections 2-4, in mesh form; docs/bennis_on_meshes.md): the faces it covers, a flat point for
/// each of its vertices, and the metric of each ring it grew by. Rings play the role of the grid's
/// curves C_i.: ring k on the left (right) of the initial curve holds the faces whose farthest vertex
/// is k edges from the curve, on the side of the curve they were reached from.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct MeshPiece {
  std::vector<int> curve;     ///< the initial curve as a vertex path (closed: last == first)
  std::vector<int> faces;     ///< mesh faces, in the order they were added
  std::vector<int> ring;      ///< per face: -k on the left of the curve, +k on the right (k >= 1)
  std::vector<int> vertices;  ///< mesh vertices of the faces, ascending
  MatrixX2d P;                ///< flat point of each entry of `vertices`, mm
  int left_rings = 0, right_rings = 0;
  /// Cr (eq. 1 in ring form) of each ring, left far .. near, 0 for the initial curve, right near .. far:
  /// left_rings + 1 + right_rings entries.
  std::vector<double> curve_metric;
  std::string metric = "Cr";
  int iterations = 0;  ///< relaxation iterations (relax only)
  bool converged = true;
  bool diverged = false;
  bool over_threshold = false;  ///< no ring met its threshold: the better first ring was kept above it
  bool automatic = false;       ///< the initial curve was chosen by the automatic rule
  double ms = 0;                ///< time of the development and relaxation
  std::vector<std::string> notes;

  /// Cr of the ring of face entry k (faces[k]).
  double face_metric(size_t k) const { return curve_metric[static_cast<size_t>(ring[k] + left_rings)]; }
};

}  // namespace unfurl
