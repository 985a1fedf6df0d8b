#pragma once
/// The convergent relaxation of a mesh piece: the one local/global solver (energy/local_global.h) on
/// the mesh form of the grid relaxation's energy (energy/relax_energy.h). What the angle preserver
/// keeps (Bennis et al. 1991, section 3.3) — chord lengths and the angles between neighbouring chords —
/// is, on a mesh, each triangle's shape; so one rotation per face of the piece, one term per side:
///
///   E(P) = min over R_f in SO(2) of  sum_f sum_{sides ab of f} | (P_b - P_a) - R_f e_ab |^2 / |e_ab|^2,
///
/// e_ab the side in the face's own plane (triangle_frame.h), relative weights as in the grid form.
/// E = 0 iff every face keeps its shape, i.e. the piece is developed isometrically (a developable
/// mesh gives E = 0 at its development, so the relaxation leaves it alone). The grid form's per-point
/// tangent-plane chords are not used: across a triangle's diagonal the tangent-plane projection
/// changes the chord's direction, so that energy is not zero at an exact development of a mesh. One
/// vertex (the middle of the initial curve) is pinned.
#include "core/flatten/grid/relax.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/flatten/mesh/mesh_piece.h"

namespace unfurl {

/// The most contacts (of a piece's outline with itself, or of a triangle with its area floor) that
/// relax_mesh_piece holds (each a new factorisation) before it stops at the fold bound. At 32,
/// libcgal-demo's fandisk_large kept a piece of 12 015 faces stopped (its free minimum crosses its
/// outline 98 times; it meets the rule after 66 contacts, E 62.7 -> 13.5, 0.8 s more).
inline constexpr int kMaxContacts = 128;

/// E(P) above for the piece's current points.
double mesh_relax_energy(const MeshGraph& g, const MeshPiece& piece);

/// Relaxes piece.P by local/global minimisation of E (opts.energy_tolerance, opts.max_iterations;
/// the centroid rule of section 4.2 is a grid stencil and has no mesh form: InvalidInput when
/// opts.relaxation is Centroid), Anderson's history kept across rejected mixes
/// (LocalGlobalOptions::restart_on_reject = false). The relaxed points are kept when the piece stays
/// flip-free and free of self-overlap (check_flattening). Where they do not (the minimum folds the
/// piece), the relaxation is run again, from the free run's last fold-free iterate 2^k (else the
/// development), with every step held by the fold bound (relax_step_bound.h: no face under its area
/// floor, which is the development's, no outline crossing); where the outline holds a step, the
/// ends of the two segments in contact are fixed, where a face's area floor holds it, that face's
/// corners are, and the relaxation goes on (at most kMaxContacts contacts, in the same iteration
/// budget, the first factorisation released before the first contact's) until a whole step meets
/// the stopping rule (converged, with a note naming the contacts). A stop the bound makes (contacts
/// or budget spent) is converged = false with a note; a held run that still folds keeps the last
/// fold-free iterate 2^k, or the development. Sets
/// iterations (of the run kept, its contact rounds summed) and converged.
MeshPiece relax_mesh_piece(const MeshGraph& g, const MeshPiece& piece, const RelaxOptions& opts = {});

}  // namespace unfurl
