#include "curve_tool.h"

#include <chrono>
#include <exception>

#include "core/curves/draw_surface_curve.h"
#include "core/error.h"
#include "core/io/surface_curves_json.h"

namespace unfurl::viewer {

namespace {

// Redraws c.jagged from its picks; throws what draw_surface_curve throws.
void redraw(ToolCurve& c, const MeshGraph& g) {
  c.jagged = c.picks.size() >= 2 ? draw_surface_curve(g, c.picks, c.closed, c.name) : SurfaceCurve{c.name, false, {}};
  c.smoothed.reset();
  c.stale = true;
  c.pending = 0;
}

}  // namespace

const SurfaceCurve& cut_curve(const ToolCurve& c) {
  return c.smooth && c.smoothed && !c.stale && c.pending == 0 ? c.smoothed->curve : c.jagged;
}

bool add_curve_point(CurveTool& tool, const MeshGraph& g, const SurfacePoint& p) {
  const bool fresh = tool.current < 0 || tool.current >= static_cast<int>(tool.curves.size());
  ToolCurve added;
  ToolCurve& c = fresh ? added : tool.curves[static_cast<size_t>(tool.current)];
  if (fresh) c.name = "curve " + std::to_string(tool.curves.size());
  const ToolCurve before = c;
  c.picks.push_back(p);
  try {
    if (c.picks.size() == 1) {  // one point: only its check (draw_surface_curve checks the others)
      SurfaceCurveSet one{g.mesh->num_vertices(), {SurfaceCurve{c.name, false, {p, p}}}};
      check_surface_curves(*g.mesh, one, "pick");
    }
    redraw(c, g);
  } catch (const std::exception& e) {
    c = before;
    tool.error = e.what();
    return false;
  }
  if (fresh) {
    tool.curves.push_back(std::move(added));
    tool.current = static_cast<int>(tool.curves.size()) - 1;
  }
  tool.error.clear();
  ++tool.serial;
  return true;
}

namespace {

bool same_point(const SurfacePoint& a, const SurfacePoint& b) {
  return a.kind == b.kind && a.v0 == b.v0 && a.v1 == b.v1 && a.face == b.face && a.t == b.t && a.bary == b.bary;
}

}  // namespace

bool preview_curve_point(CurveTool& tool, const MeshGraph& g, const std::optional<SurfacePoint>& p) {
  const bool drawing = p && tool.current >= 0 && tool.current < static_cast<int>(tool.curves.size()) &&
                       !tool.curves[static_cast<size_t>(tool.current)].picks.empty() &&
                       !tool.curves[static_cast<size_t>(tool.current)].closed;
  if (!drawing) {
    if (!tool.preview_to && tool.preview.points.empty()) return false;
    tool.preview_to.reset();
    tool.preview = SurfaceCurve{"preview", false, {}};
    ++tool.preview_serial;
    return true;
  }
  const SurfacePoint& from = tool.curves[static_cast<size_t>(tool.current)].picks.back();
  if (tool.preview_to && same_point(*p, *tool.preview_to) && !tool.preview.points.empty() &&
      same_point(tool.preview.points.front(), from))
    return false;
  tool.preview_to = *p;
  try {
    tool.preview = draw_surface_curve(g, {from, *p}, false, "preview");
  } catch (const std::exception&) {
    tool.preview = SurfaceCurve{"preview", false, {}};  // another component, or off the mesh: nothing to show
  }
  ++tool.preview_serial;
  return true;
}

bool undo_curve_point(CurveTool& tool, const MeshGraph& g) {
  if (tool.curves.empty()) return false;
  if (tool.current < 0 || tool.current >= static_cast<int>(tool.curves.size()))
    tool.current = static_cast<int>(tool.curves.size()) - 1;
  ToolCurve& c = tool.curves[static_cast<size_t>(tool.current)];
  ++tool.serial;
  tool.error.clear();
  if (c.closed) {  // first reopen it
    c.closed = false;
  } else if (!c.picks.empty()) {
    c.picks.pop_back();
  }
  if (c.picks.empty()) {
    tool.curves.erase(tool.curves.begin() + tool.current);
    tool.current = -1;
    return true;
  }
  redraw(c, g);  // fewer picks of a curve that was drawn: cannot fail
  return true;
}

bool close_curve(CurveTool& tool, const MeshGraph& g) {
  if (tool.current < 0 || tool.current >= static_cast<int>(tool.curves.size())) {
    tool.error = "close: no curve is being drawn";
    return false;
  }
  ToolCurve& c = tool.curves[static_cast<size_t>(tool.current)];
  c.closed = true;
  try {
    redraw(c, g);
  } catch (const std::exception& e) {
    c.closed = false;
    redraw(c, g);
    tool.error = std::string("close: ") + e.what();
    return false;
  }
  tool.current = -1;
  tool.error.clear();
  ++tool.serial;
  return true;
}

void finish_curve(CurveTool& tool) {
  if (tool.current >= 0 && tool.current < static_cast<int>(tool.curves.size()) &&
      tool.curves[static_cast<size_t>(tool.current)].jagged.points.empty()) {
    tool.curves.erase(tool.curves.begin() + tool.current);
    ++tool.serial;
  }
  tool.current = -1;
}

bool remove_curve(CurveTool& tool, int k) {
  if (k < 0 || k >= static_cast<int>(tool.curves.size())) return false;
  tool.curves.erase(tool.curves.begin() + k);
  if (tool.current == k) tool.current = -1;
  if (tool.current > k) --tool.current;
  ++tool.serial;
  return true;
}

int turning_rises(const SmoothCurveResult& r) {
  int rises = 0;
  const std::vector<double>& h = r.turning_history;
  for (size_t k = 1; k < h.size(); ++k)
    if (h[k] - h[k - 1] > kTurningRiseAllowed * h[0]) ++rises;
  return rises;
}

void restale_curves(CurveTool& tool) {
  for (ToolCurve& c : tool.curves) c.stale = true;
}

int smooth_curves(CurveTool& tool, const MeshGraph& g) {
  const auto t0 = std::chrono::steady_clock::now();
  int n = 0;
  for (ToolCurve& c : tool.curves) {
    if (!c.stale && c.pending == 0) continue;
    c.stale = false;
    c.pending = 0;
    c.smoothed.reset();
    if (!c.smooth || c.jagged.points.size() < 2) continue;
    try {
      c.smoothed = smooth_surface_curve(g, c.jagged, tool.smoothing);
    } catch (const std::exception& e) {
      tool.error = c.name + ": " + e.what();
    }
    ++n;
  }
  if (n > 0) {
    tool.smooth_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    tool.smoothed_count = n;
    ++tool.serial;
  }
  return n;
}

CurveSmoothingInput stale_curves_job(CurveTool& tool, std::shared_ptr<const MeshGraph> g, CurveSmoothingWorker& worker) {
  CurveSmoothingInput in;
  in.graph = std::move(g);
  in.options = tool.smoothing;
  for (ToolCurve& c : tool.curves) {
    if (!c.stale) continue;
    c.stale = false;
    if (!c.smooth || c.jagged.points.size() < 2) {
      c.pending = 0;
      if (c.smoothed) ++tool.serial;
      c.smoothed.reset();
      continue;
    }
    c.pending = worker.ticket();
    in.items.push_back({c.pending, c.jagged});
  }
  return in;
}

int apply_curve_smoothing(CurveTool& tool, const CurveSmoothingOutcome& outcome) {
  int n = 0;
  for (const CurveSmoothingResult& r : outcome.results) {
    ToolCurve* c = nullptr;
    for (ToolCurve& k : tool.curves)
      if (k.pending == r.ticket) c = &k;
    if (!c) {
      ++tool.dropped_results;
      continue;
    }
    c->pending = 0;
    c->smoothed = r.smoothed;
    if (!r.error.empty()) tool.error = c->name + ": " + r.error;
    ++n;
  }
  if (n > 0) {
    tool.smooth_ms = outcome.ms;
    tool.smoothed_count = n;
    ++tool.serial;
  }
  return n;
}
SurfaceCurveSet tool_curve_set(const CurveTool& tool, int vertex_count) {
  SurfaceCurveSet set;
  set.vertex_count = vertex_count;
  for (const ToolCurve& c : tool.curves)
    if (cut_curve(c).points.size() >= 2) set.curves.push_back(cut_curve(c));
  if (set.curves.empty())
    throw InvalidInput(error_message("curve tool", "no curve with two or more points to cut along or save"));
  return set;
}

void save_tool_curves(const CurveTool& tool, int vertex_count, const std::string& path) {
  write_surface_curves(path, tool_curve_set(tool, vertex_count));
}

void add_loaded_curves(CurveTool& tool, const TriMesh& mesh, const SurfaceCurveSet& set, const std::string& where) {
  if (set.vertex_count != mesh.num_vertices())
    throw InvalidInput(error_message(where, "drawn on a mesh of " + std::to_string(set.vertex_count) +
                                                " vertices, the shown mesh has " + std::to_string(mesh.num_vertices())));
  check_surface_curves(mesh, set, where);
  for (const SurfaceCurve& s : set.curves) {
    ToolCurve c;
    c.name = s.name.empty() ? "curve " + std::to_string(tool.curves.size()) : s.name;
    c.closed = s.closed;
    c.jagged = s;
    c.smooth = false;
    c.stale = false;
    tool.curves.push_back(std::move(c));
  }
  tool.current = -1;
  ++tool.serial;
}

void load_tool_curves(CurveTool& tool, const TriMesh& mesh, const std::string& path) {
  add_loaded_curves(tool, mesh, read_surface_curves(path), path);
}

std::vector<render::Segment3> surface_curve_segments(const TriMesh& mesh, const SurfaceCurve& curve) {
  std::vector<render::Segment3> out;
  const MatrixX3d P = positions(mesh, curve);
  const Eigen::Index n = P.rows();
  const Eigen::Index segments = curve.closed ? n : n - 1;
  for (Eigen::Index k = 0; k < segments; ++k) {
    const Eigen::Vector3d a = P.row(k), b = P.row((k + 1) % n);
    if (a != b) out.push_back({a, b});
  }
  return out;
}

std::vector<render::Segment3> pick_markers(const TriMesh& mesh, const CurveTool& tool, double size) {
  std::vector<render::Segment3> out;
  for (const ToolCurve& c : tool.curves)
    for (const SurfacePoint& p : c.picks) {
      const Eigen::Vector3d x = position(mesh, p);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d d = 0.5 * size * Eigen::Vector3d::Unit(k);
        out.push_back({x - d, x + d});
      }
    }
  return out;
}

}  // namespace unfurl::viewer
