#pragma once
/// One viewer computation as a plain function from values to values (no GL, no ImGui): load the
/// source (sample a built-in surface or read a mesh file), flatten it with the chosen method and the
/// picked pieces, and measure every piece. flatten_worker.h runs it off the UI thread.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/parse/face_groups.h"
#include "core/analysis/distortion.h"
#include "core/cad/cad_model.h"
#include "core/curves/cut_along_curves.h"
#include "core/flatten/flatten_cut.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/flattening.h"
#include "core/flatten/progress.h"
#include "core/flatten/registry.h"
#include "core/io/length_unit.h"
#include "core/surface/parametric_surface.h"
#include "core/surface/sampled_grid.h"
#include "piece_list.h"

namespace unfurl::viewer {

/// A built-in or formula surface with parameter overrides and its grid size.
struct SurfaceSpec {
  SurfaceSpec(std::string name_ = "cone", std::map<std::string, double> params_ = {}, int nu_ = 0, int nv_ = 0,
              std::string formula_ = {}, std::string domain_ = {})
      : name(std::move(name_)), params(std::move(params_)), nu(nu_), nv(nv_), formula(std::move(formula_)),
        domain(std::move(domain_)) {}
  std::string name;  ///< a built-in's name, or the formula's label
  std::map<std::string, double> params;
  int nu = 0, nv = 0;   ///< 0: the surface's default grid
  std::string formula;  ///< non-empty: the surface is these statements (surface_formula.h), not a built-in
  std::string domain;   ///< non-empty: the formula's domain "U0:U1, V0:V1" replaced (--domain)
  bool operator==(const SurfaceSpec&) const = default;
};

/// The surface of a spec: the built-in, or the formula compiled (make_formula_surface, its faults
/// named "formula:LINE" with their column). Throws FormulaError / InvalidInput.
SurfacePtr make_spec_surface(const SurfaceSpec& spec);

/// The spec's grid: its own, else the surface's default (a formula's `grid =`, else 65 x 65).
std::pair<int, int> spec_grid(const SurfaceSpec& spec, const ParametricSurface& surface);

/// What is being flattened, loaded once and shared (read-only) by the jobs that reuse it.
struct LoadedSource {
  std::optional<SurfaceSpec> spec;       ///< set for a built-in or formula surface (grid size filled in)
  std::optional<SurfaceSpec> requested;  ///< the spec as asked for (grid 0 = default), for reuse
  std::string mesh_path;                 ///< set for a mesh file
  LengthUnit mesh_units = LengthUnit::mm;  ///< the unit its coordinates were read in (V is in mm)
  SurfacePtr surface;                    ///< surfaces only
  std::optional<SampledGrid> grid;       ///< surfaces only
  std::string note;                      ///< a remark on the surface (non-orientable: how it is cut), or the mesh reader's notes
  TriMesh catmull;  ///< left of the split view: Catmull's mapping (mm) or, for a mesh, a planar projection
  std::string catmull_label;
  std::optional<TriMesh> mesh;  ///< mesh file only
  /// A CAD file (STEP, IGES: mesh_path names it) read whole (read_cad_model); its faces are sampled
  /// and flattened face by face (flatten_cad) as `unfurl flatten` does; catmull is each face's (u,v).
  std::shared_ptr<const CadModel> cad;
  std::pair<int, int> cad_grid{0, 0};  ///< the grid its catmull was sampled on
  /// Surfaces only: the grid welded into a mesh (grid_to_mesh, no UVs), the one `unfurl sample --out
  /// X.obj` writes on the same grid: what seam curves are drawn on and cut along.
  std::optional<TriMesh> grid_mesh;
  std::string description;      ///< for the panels, e.g. "cone 61 x 41"
  /// The mesh seam curves are drawn on and cut along: the mesh file's, or the surface's grid_mesh.
  const TriMesh* curve_mesh() const { return mesh ? &*mesh : grid_mesh ? &*grid_mesh : nullptr; }
  /// What the curves drawn on it belong to: the mesh file, or the surface as sampled (name, grid,
  /// parameters); curves drawn on one source are dropped on another.
  std::string curve_key() const;
};

/// Everything a job needs, copied in.
struct FlattenInput {
  std::optional<SurfaceSpec> surface;         ///< a built-in surface, or
  std::string mesh_path;                      ///< a mesh file (OBJ, OFF, glTF, GLB, STL, PLY) or a CAD file (STEP, IGES)
  std::pair<int, int> cad_grid{65, 65};       ///< CAD files: the grid of every face (as --grid)
  cli::FaceGroups join_faces;                 ///< CAD files: the faces joined into one piece each (--join-faces)
  LengthUnit mesh_units = LengthUnit::mm;     ///< the unit of its coordinates (scaled to mm on reading)
  std::shared_ptr<const LoadedSource> reuse;  ///< the previous source, kept if it is the same one
  std::string method = "geodesic";
  FlattenOptions options;  ///< the method options (registry); options.pieces is replaced by `pieces`
  PieceList pieces;
  /// Cut the mesh (a surface: its grid_mesh) along these curves first and flatten the pieces
  /// (flatten_cut, as `unfurl flatten --cuts`, with a method that takes meshes); `cuts_name` (the file, or the curve tool) starts the cut's messages.
  std::optional<SurfaceCurveSet> cuts;
  std::string cuts_name;
};

struct FlattenOutput {
  std::shared_ptr<const LoadedSource> source;
  Flattening flat;      ///< its charts carry every piece's figures; no chart when none is picked and auto cover is off
  double ms = 0;        ///< whole flattening
  std::string warning;  ///< e.g. a mesh without UVs shown with a projection
  /// What check_flattening found wrong with `flat` (shown in red beside the status); empty for a
  /// result that passed, for the projection shown in place of a result, and for no piece at all.
  std::vector<Problem> problems;
  PieceList list;       ///< the piece list this was computed from
  std::string method;   ///< and the method
  std::optional<SurfaceCurveSet> cuts;  ///< and the curves it was cut along (FlattenInput::cuts)
  std::string cuts_name;
  std::shared_ptr<const CutResult> cut;  ///< the cut, when `cuts` (the result's vertices are cut->refined's)
  CutSeams seams;                         ///< the cut's seams in the result (cut_seams)
};

/// Loads `in`'s source (or keeps in.reuse when it is the same surface spec or path). Throws what
/// make_spec_surface, sample_grid, read_mesh and read_cad_model throw (InvalidInput, IoError), and
/// InvalidInput for a formula surface singular on its grid (require_regular_samples) and for a CAD
/// file in a build without Open CASCADE.
std::shared_ptr<const LoadedSource> load_source(const FlattenInput& in);

/// Loads and flattens: built-in surfaces with flatten_grid, mesh files with flatten_mesh (piece methods
/// with pieces_options(in.pieces): their mesh curves grow first, as the isoparametrics do on a grid;
/// in.options for the rest). A picked curve the mesh refuses throws (the pick's error); any other
/// refusal of a mesh shows it with its projection and a warning. `progress` (may be null) is
/// checked between pieces and relaxation iterations. Throws InvalidInput / IoError / SolverError for
/// bad input, InvalidInput "<what>: needs about N GB, more than the M GB available" before sampling
/// or flattening what would not fit in memory (cli::require_memory, as `unfurl flatten`), and
/// Cancelled when cancelled. With in.cuts (mesh files only, else InvalidInput), the mesh is cut along
/// them (cut_along_curves, which refuses curves drawn on another mesh) and the pieces are flattened by
/// flatten_cut with the automatic pieces of in.pieces (picked pieces are refused: their vertices are
/// the uncut mesh's); a method that refuses the cut mesh throws (no projection is shown for a cut).
/// A CAD file is flattened by flatten_cad on in.cad_grid, its faces in in.join_faces joined
/// (join_faces.h; "all": connected_face_groups); what it refuses throws.
FlattenOutput run_flatten_job(const FlattenInput& in, Progress* progress);

/// The red note of the status line: "N problem(s) in this result:" and one line per problem.
std::vector<std::string> problem_lines(const FlattenOutput& out);

}  // namespace unfurl::viewer
