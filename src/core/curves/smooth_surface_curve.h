#pragma once
/// Smoothing a jagged curve on a triangle mesh with bounded deviation (Lawonn 2014, section 3.2;
/// design and derivations in docs/curve_smoothing.md). Every point stays on an edge or at a vertex, so
/// each segment stays inside one triangle; no point leaves the envelope of radius max_deviation around
/// the initial curve; points are split where the curve passes a vertex and merged where a triangle
/// holds three consecutive points, so the curve has one point per crossed edge, as fine as the
/// tessellation it runs over.
///
/// One iteration is a Gauss-Seidel sweep of the curve (the open ends stay). The text of Lawonn 2014 at
/// hand ends at the overview of section 3.2.4 (initialisation; Laplacian smoothing with weights, the
/// points moving along the edges inside a user-given region; splitting and merging), so the weights
/// below are this project's, derived from those requirements (docs/curve_smoothing.md):
/// - S1, a point p_i on edge e = (v0, v1) between p_{i-1} (in face f1 of e) and p_{i+1} (in f2) moves
///   along e towards
///     t_i^target = (1 - beta) t*_i + beta ta_i,   t_i <- t_i + omega (t_i^target - t_i), omega = 1.6
///   where t*_i is where the chord p_{i-1} p_{i+1} crosses e once f1 and f2 are unfolded into one plane
///   about e (the point where the intrinsic turning at p_i is zero: the discrete Laplacian of the
///   curve taken along e, as Martinez et al. 2005 straighten), ta_i the point of e nearest the initial
///   curve, and beta = `balance`. Reaching an end puts the point at that vertex; short of it, it stops
///   `snap` of the edge from the end.
/// - S2, a point at a vertex w whose neighbours make an angle alpha < pi about w on one side is
///   split into one point per spoke w-u_j of that side: with that side's faces unfolded about w, the
///   chord p_{i-1} p_{i+1} meets spoke j at r_j and the new point goes to s r_j, s = 1 - beta (or
///   the least s keeping every point `snap` off w; none when that exceeds 1 - beta).
/// - C, points sitting at the snap margin of one vertex become that vertex; M, a point that shares
///   a face with both neighbours is removed.
/// A step is taken only when every segment it makes stays inside the envelope (each of its points,
/// not only its ends, within max_deviation of the initial curve: PolylineDistance::segment_within);
/// S1 tries the over-relaxed step and then halvings of it, S2 the chord scaled towards w, and an M
/// or C that would leave the envelope is not taken. From sweep 20 on, each sweep ends with the coarse
/// step (stretch_fixpoint.h): every stretch of points the envelope did not hold moves at once to the
/// fixed point of S1 on its unfolded strip of faces, when all its segments stay in the envelope
/// (else the stretch is split at its point farthest from the initial curve). Such sweeps, taken as
/// they come, are the free iteration (`free`): its total turning rises in sweeps where points pass
/// vertices (a crossing of a vertex of positive angle defect costs turning, Gauss-Bonnet) and the
/// result is its sweep of least turning.
///
/// By default (docs/curve_smoothing.md, "Monotone decrease") the total turning after each step
/// (`turning_history`) is at most the one before, by construction, for every balance. A step is
///   - a compound step: free sweeps are run from the last step's curve, up to 10 of them (after a
///     window of discarded sweeps the next is half as long, down to 3; back to 10 once one is taken),
///     and the first whose total does not exceed the last step's is taken (the sweeps before it,
///     which rose, are intermediate states of the one step, never results), so the descent crosses
///     the turning barriers of vertices as the free iteration does (a safeguard of the kind of the
///     watchdog technique, Chamberlain et al. 1982, on the total turning);
///   - else a checked sweep from the last step's curve (the free sweeps discarded), in which a step is
///     taken only when the terms it changes (those of the points from the one before it to the one
///     after it, or of a stretch and its two anchors) do not rise in sum: S1 tries the over-relaxed
///     step, then the full step onto the chord and its halvings; a step landing on a vertex passes it
///     in the same move (the landing and S2's split of that vertex together); C is the passing of a
///     vertex by the run of points on its edges after an edge point within 5% of it. The full S1 step,
///     its parts, S2 at any scale in (0, 1] and M cannot raise the turning in exact arithmetic (the
///     chord's direction lies between those of the segments it replaces); the overshoot, a landing on
///     a vertex of positive angle defect, C and the coarse step can, and are then refused.
/// `monotone` makes every step one sweep (one free sweep, else the checked sweep): slower, and on
/// the meshes of a sphere it stops at more turning, where the crossings of positive-defect vertices
/// it refuses are the way to the great circle. A step whose change is within rounding (1e-13 rad per
/// term) is taken when it shortens the curve, so the history rises by rounding only (a rise beyond
/// kTurningRiseAllowed of the input's turning is reported as a problem). With balance > 0 the targets
/// lean towards the initial curve and a checked step is still taken only where it does not raise the
/// turning: the balance holds points back, it never buys closeness with turning. The result is the
/// step of least turning, the last or one within rounding of it.
#include <string>
#include <vector>

#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

struct SmoothCurveOptions {
  /// Radius of the envelope: no point of the result is farther than this (mm, > 0) from the initial
  /// curve, the distance being the 3D distance from the point to the initial polyline (its nearest
  /// point on any segment).
  double max_deviation = 1;
  /// beta in [0, 1): 0 is as smooth as the envelope allows; towards 1 each step leans towards the
  /// initial curve (S1, S2).
  double balance = 0;
  int max_iterations = 200;  ///< iteration bound (>= 1)
  /// Stop when 30 sweeps in a row have not lowered the total turning (the least so far) by this share
  /// of the input's total turning (>= 0; 0: run until no point moves by 1e-6 of its edge, or max_iterations).
  double min_decrease = 1e-4;
  /// Stop once the mean |k_g| (1/mm) is at or below this: the "desired curvature" of Lawonn's step 1
  /// (0: off).
  double target_mean_abs_kg = 0;
  /// Share of an edge's length (0 < snap < 0.5) within which a point at an end of its edge is put at
  /// that vertex. The spacing bound: consecutive points in a triangle T are at least snap * h_min(T)
  /// apart (h_min the smallest altitude of T) and at most the longest edge of T.
  double snap = 0.002;
  /// Every step one sweep (one free sweep, else the checked sweep; no compound steps): the turning
  /// never rises from sweep to sweep, as by default from step to step. Off by default: on a sphere's
  /// mesh it stops at a curve of more turning, farther from the great circle, and takes more sweeps.
  bool monotone = false;
  /// The free iteration: every sweep taken unchecked, so the turning history can rise (points passing
  /// vertices, the over-relaxation); the result is its sweep of least turning. Off by default (not
  /// with `monotone`); it reaches at most the default's quality, in about the same time.
  bool free = false;
};

/// Why the iterations ended.
enum class SmoothStop { converged, target_reached, iteration_limit };

/// The name of a stop reason as reports print it ("converged", "target reached", "iteration limit").
const char* smooth_stop_name(SmoothStop s);

/// The smoothed curve and its figures.
/// The rise of the turning history from one sweep to the next, as a share of its first value, beyond
/// which a rise is not rounding: the smoothing (but `free`) reports a larger one as a problem, and the viewer
/// counts the rises above it (docs/curve_smoothing.md, "Monotone decrease").
inline constexpr double kTurningRiseAllowed = 1e-9;

struct SmoothCurveResult {
  SurfaceCurve curve;                          ///< on the mesh (check_surface_curves passes), same name and closedness
  int iterations = 0;                          ///< steps taken (a sweep or a compound step of sweeps; `sweeps` below)
  double turning_before = 0;                   ///< total turning of the input, radians (curve_turning.h)
  double turning_after = 0;                    ///< of the result
  double bending_before = 0;                   ///< bending energy of the input (the integral of k_g^2 ds), 1/mm
  double bending_after = 0;                    ///< of the result
  double mean_kg_before = 0;                   ///< mean |k_g| of the input, 1/mm
  double mean_kg_after = 0;                    ///< of the result
  double length_before = 0, length_after = 0;  ///< mm
  double max_deviation = 0;                    ///< farthest point of the result from the initial curve, mm
  /// Farthest point of any segment of the result from the initial curve (to 1e-6 of max_deviation),
  /// mm: at least max_deviation; the steps keep it within the bound too.
  double max_segment_deviation = 0;
  SmoothStop stop = SmoothStop::converged;
  /// Total turning after the input's near-vertex points are snapped ([0]) and after each step:
  /// non-increasing (up to rounding; see above) but with `free`, where it can rise.
  std::vector<double> turning_history;
  /// The step returned (0: the input after snapping): the one of least turning, the last or one whose
  /// turning is within rounding of the last (with `free` any sweep).
  int best_iteration = 0;
  /// The free sweeps taken (unchecked steps, their total not above the last step's: alone or ending a
  /// compound step; 0 with `free`, where no sweep is checked).
  int free_sweeps = 0;
  /// The steps made of more than one free sweep (the default's compound steps).
  int compound_steps = 0;
  /// The free sweeps run and not taken (a window whose sweeps all ended above the last step's
  /// turning, followed by a checked sweep).
  int discarded_sweeps = 0;
  /// The steps taken as a checked sweep (every step in it keeping the turning), each after the free
  /// sweeps it discarded.
  int checked_sweeps = 0;
  /// All the sweeps run: free_sweeps + discarded_sweeps + checked_sweeps (with `free`: iterations).
  int sweeps = 0;
  std::vector<std::string> problems;  ///< what the result's own check found (empty when none)
};

/// Smooths `initial` (a curve on g.mesh; its open ends stay where they are) as described above.
/// Throws InvalidInput "curve: ..." when the curve is not on the mesh (check_surface_curves) or
/// "--max-deviation"/"balance"/... for an option out of range.
SmoothCurveResult smooth_surface_curve(const MeshGraph& g, const SurfaceCurve& initial,
                                       const SmoothCurveOptions& opts = {});

}  // namespace unfurl
