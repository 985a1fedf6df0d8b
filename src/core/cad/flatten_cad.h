#pragma once
/// Flattening a CAD model face by face: each face sampled on its own (u,v) domain (face_grid.h) and
/// flattened by the chosen method over the quads inside its trim, its charts named "face K", the
/// charts of all faces laid out together; the trim curves carried into the charts as outlines and the
/// edges shared by two faces reported as seams (flat lengths on both sides against the 3D length,
/// as the pattern's seams are).
#include <string>
#include <utility>
#include <vector>

#include "core/cad/cad_model.h"
#include "core/flatten/flattening.h"
#include "core/flatten/registry.h"

namespace unfurl {

struct CadFlattenOptions {
  std::pair<int, int> grid{65, 65};  ///< nu x nv samples of every face's (u,v) box
  std::vector<int> faces;            ///< the faces to flatten (0-based); empty: all
  /// Groups of faces each joined into one mesh (join_faces.h) and flattened as one by a mesh method;
  /// every face of a group is flattened (added to `faces` when that is not empty). Empty: none.
  std::vector<std::vector<int>> join;
};

/// What became of one face.
struct CadFaceResult {
  int face = 0;
  std::string kind;
  int first_chart = 0, num_charts = 0;  ///< its charts in the result, first_chart..+num_charts-1 (a joined
                                        ///< face: its join's charts, which it shares)
  int join = -1;                        ///< its join in CadFlattening::joins, or -1: flattened alone
  int outside_quads = 0;                ///< quads left out by the trim: no corner inside
  int crossed_quads = 0;                ///< quads the trim crosses, their triangles clipped to it
  bool trimmed() const { return outside_quads > 0 || crossed_quads > 0; }
  /// Each boundary edge of the face carried into its charts (locate_on_charts), placed, mm: on a
  /// trimmed face the outline of its clipped triangles (clip_to_trim.h), up to a chord's sagitta.
  std::vector<MatrixX2d> flat_outline;
  double outline_gap_mm = 0;  ///< the largest distance from a boundary sample to the face's triangles
  double outline_mm = 0;      ///< 3D length of the sampled boundary
  double flat_outline_mm = 0; ///< length of its flat image
};

/// An edge shared by flattened faces, with its lengths.
struct CadSeam {
  int edge = 0;
  std::vector<int> faces;
  double length_mm = 0;          ///< exact 3D length of the edge
  std::vector<double> flat_mm;   ///< its flat length in each face's charts, as `faces`
};

/// Faces joined into one piece (join_faces.h) and what became of them.
struct CadJoin {
  std::vector<int> faces;
  std::vector<int> joined_edges;  ///< the edges welded: no seam there
  std::vector<int> open_edges;    ///< edges between faces of the join left open (seams, in `seams`)
  int first_chart = 0, num_charts = 0;
  int vertices = 0, triangles = 0;  ///< of the welded mesh
  int boundary_loops = 0, euler_characteristic = 0;
  bool disc = true;  ///< the welded mesh is a disc (else the method's automatic pieces cut it)
};

struct CadFlattening {
  Flattening result;
  std::vector<CadFaceResult> faces;
  std::vector<CadJoin> joins;
  std::vector<CadSeam> seams;  ///< the edges both of whose faces were flattened, the joined ones left out
};

/// Flattens the faces of `model` with `method` (any method that works on sampled surfaces): an
/// untrimmed face as a sampled surface (flatten_grid); a trimmed one by the piece methods over its
/// whole (u,v) box (the surface beyond the trim included: the grid pieces are rectangles, so grown
/// over the quads inside the trim alone they could not cover a disc-like face as one piece), by the
/// others as the mesh of its free quads (every quad with a corner inside the trim; flatten_mesh, with
/// (u,v) as texture coordinates for catmull); its charts then clipped to the trim
/// (clip_chart_to_trim), so their outline is the developed trim, and those left empty dropped. The
/// faces of each group of `cad.join` are welded into one mesh (join_faces) and flattened by the method
/// on meshes (flatten_mesh), its charts named "faces 0+1"; a join that is no disc is said in a note.
/// Throws InvalidInput naming the file and face for a face index outside the model, a face in two
/// groups, a method that does not work on sampled surfaces (on meshes, for a join), and whatever
/// sampling, joining or the method refuses.
CadFlattening flatten_cad(const CadModel& model, const std::string& method, const FlattenOptions& opts = {},
                          const CadFlattenOptions& cad = {});

}  // namespace unfurl
