#pragma once
/// The flattening methods, each with its functions and its typed options: the one table the command
/// line (flags and help), the viewer (widgets) and the README reference are generated from. No code
/// outside this file tests a method's name.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/flatten/charts/auto_pieces.h"
#include "core/flatten/charts/match_seams.h"
#include "core/flatten/flattening.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/grid/relax.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/lae.h"
#include "core/flatten/mesh/flip_free.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// The options of every method, typed: the piece driver's (curves, thresholds, automatic rule, part:
/// the piece methods), the relaxation's (relax), ARAP's (arap), the length-area energy's (lae), the
/// flip-free map's (flipfree), the automatic pieces of the mesh methods on meshes (charts: lscm,
/// arap, flipfree, lae) and the seam matching every method but catmull reads (seams). Each method
/// reads only its own.
struct FlattenOptions {
  PiecesOptions pieces;
  RelaxOptions relax;
  ArapOptions arap;
  LaeOptions lae;
  FlipFreeOptions flipfree;
  AutoPiecesOptions charts;
  SeamMatchOptions seams;
};

/// One option of a method as the command line and the viewer see it: `--name VALUE`. Values are
/// numbers; a Choice's value is the index of its choice. get/set read and write the typed field of
/// FlattenOptions it stands for.
struct MethodOption {
  enum class Kind { Number, Integer, Choice };
  std::string name;  ///< flag without "--" and viewer label, e.g. "max-iterations"
  Kind kind = Kind::Number;
  std::string help;
  double min = 0, max = 0;           ///< Number, Integer: allowed range (max may be infinite)
  bool min_open = false;             ///< the range excludes min: (min, max]
  bool infinity = false;             ///< Number with max = inf: inf itself is allowed (written "inf")
  std::vector<std::string> choices;  ///< Choice: the names, in the order of the enum they stand for
  bool piece = false;                ///< an option of the piece driver, shared by every piece method
  std::function<double(const FlattenOptions&)> get;
  std::function<void(FlattenOptions&, double)> set;

  /// The value of `opts` as text: a choice's name, an integer without decimals, else %g ("inf").
  std::string format(const FlattenOptions& opts) const;
  /// The allowed values as text: "centroid|energy", "[0, 1000000]", "(0, 1]", "[0, inf)".
  std::string range_text() const;
  /// Whether `value` is allowed: inside the range (an integer for Integer, a valid index for Choice).
  bool allows(double value) const;
};

struct MethodInfo {
  std::string name;
  std::string doc;
  bool grids = false;                 ///< works on sampled parametric surfaces
  bool meshes = false;                ///< works on triangle meshes
  bool pieces = false;                ///< grows pieces around initial curves (takes curves and thresholds)
  std::vector<MethodOption> options;  ///< every option it reads, piece options included
  /// Peak memory per vertex of a flattening, sampling and output included, in bytes (measured with
  /// /usr/bin/time -v on hemispheres of 40k to 1M vertices; see memory_estimate.h).
  double bytes_per_vertex = 1000;
  /// Flattens a sampled surface (grids) / a mesh (meshes); empty where the method does not apply.
  std::function<Flattening(const SampledGrid&, const FlattenOptions&)> on_grid;
  std::function<Flattening(const TriMesh&, const FlattenOptions&)> on_mesh;
  /// Why the method refuses meshes (when on_mesh is empty), for the error message.
  std::string mesh_refusal = "works on parametric surfaces only, not on meshes";
  /// Piece methods: the developer of one piece, and a cheaper one growing the same pieces (the
  /// candidates of the automatic rule are sized with it).
  std::function<DevelopFn(const FlattenOptions&)> develop, probe;

  /// The option called `name`, or nullptr when the method has none of that name.
  const MethodOption* option(const std::string& name) const;
  /// The identity of the option values of `opts` that this method reads (for chart ids).
  std::uint64_t options_identity(const FlattenOptions& opts) const;
};

/// Every method the core has, in a stable order.
const std::vector<MethodInfo>& flatten_methods();
/// Throws InvalidInput naming the method and listing the known ones if `name` is unknown.
const MethodInfo& find_method(const std::string& name);
/// The names of every option of every method, each once, in table order.
std::vector<std::string> all_option_names();

/// Parses `text` as the value of option `name` of `method` and sets it in `opts`. Throws InvalidInput
/// "--NAME: ..." when the method has no such option (naming the method and its options) or the value
/// is not a number in range / not one of the choices.
void set_method_option(const MethodInfo& method, const std::string& name, const std::string& text,
                       FlattenOptions& opts);

/// The piece developer of a piece method (InvalidInput for the others).
DevelopFn develop_function(const std::string& method, const FlattenOptions& opts = {});

/// Flattens a sampled surface with the named method and its options (then match_seams when
/// opts.seams.match). Throws InvalidInput for an unknown method or one that does not work on sampled
/// surfaces.
Flattening flatten_grid(const SampledGrid& g, const std::string& method, const FlattenOptions& opts = {});
/// Flattens a triangle mesh with the named method. `catmull` on a mesh takes the mesh's own texture
/// coordinates as its parameter space (InvalidInput if it has none); grid-only methods throw
/// InvalidInput naming the method. Faces oriented against their neighbours are first reversed
/// (orient_consistently: the result's mesh has the consistent faces, and a note says how many);
/// a non-orientable mesh is an InvalidInput. Seams are matched (match_seams) when opts.seams.match.
Flattening flatten_mesh(const TriMesh& m, const std::string& method, const FlattenOptions& opts = {});

}  // namespace unfurl
