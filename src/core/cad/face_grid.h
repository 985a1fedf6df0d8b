#pragma once
/// A CAD face sampled on its own (u,v) domain: the grid M_ij of its surface over the face's (u,v)
/// bounding box and the quads that reach inside the trim (Bennis et al. 1991, section 2: the grid
/// methods grow pieces over the free quads only); the quads the trim crosses are clipped to it after
/// flattening (clip_to_trim.h).
#include "core/cad/cad_model.h"
#include "core/flatten/grid/grid_piece.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

struct FaceGrid {
  SampledGrid grid;
  /// Quads outside the trim are taken from the start: a quad is free when one of its corners at
  /// least is inside the face (or on its boundary).
  QuadMask free;
  int outside_quads = 0;  ///< quads left out by the trim: no corner inside
  int crossed_quads = 0;  ///< free quads with a corner outside the trim (clipped after flattening)
  /// The trim cuts the grid: some quad lies outside or across it (false: the face fills its box).
  bool trimmed() const { return outside_quads > 0 || crossed_quads > 0; }
};

/// Samples `face` on an nu x nv grid uniform over its (u,v) bounding box and masks the quads with no
/// corner inside its trim. Throws InvalidInput (naming the face) for a grid out of range, a non-finite sample, or a
/// face with no quad inside its trim at this grid (too coarse: a finer --grid may catch it).
FaceGrid sample_face(const CadFace& face, int nu, int nv);

/// The triangles of the free quads of `fg` (triangulate_grid's split and orientation, collapsed
/// triangles left out), as indices into the grid rows. #F x 3.
MatrixX3i free_quad_triangles(const FaceGrid& fg);

}  // namespace unfurl
