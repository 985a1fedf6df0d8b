#include "cli/cad_report.h"

#include <algorithm>
#include <cmath>

namespace unfurl::cli {

nlohmann::json cad_json(const CadModel& model, const CadFlattening& f) {
  nlohmann::json faces = nlohmann::json::array(), seams = nlohmann::json::array();
  nlohmann::json joins = nlohmann::json::array();
  for (const CadJoin& j : f.joins)
    joins.push_back({{"faces", j.faces},
                     {"joined_edges", j.joined_edges},
                     {"open_edges", j.open_edges},
                     {"charts", {j.first_chart, j.num_charts}},
                     {"vertices", j.vertices},
                     {"triangles", j.triangles},
                     {"disc", j.disc},
                     {"boundary_loops", j.boundary_loops},
                     {"euler_characteristic", j.euler_characteristic}});
  for (const CadFaceResult& r : f.faces)
    faces.push_back({{"face", r.face},
                     {"join", r.join >= 0 ? nlohmann::json(r.join) : nlohmann::json(nullptr)},
                     {"kind", r.kind},
                     {"reversed", model.faces[static_cast<size_t>(r.face)].reversed},
                     {"charts", {r.first_chart, r.num_charts}},
                     {"trimmed", r.trimmed()},
                     {"outside_quads", r.outside_quads},
                     {"clipped_quads", r.crossed_quads},
                     {"outline_3d_mm", r.outline_mm},
                     {"outline_flat_mm", r.flat_outline_mm},
                     {"outline_gap_mm", r.outline_gap_mm}});
  for (const CadSeam& s : f.seams) {
    const auto [lo, hi] = std::minmax_element(s.flat_mm.begin(), s.flat_mm.end());
    seams.push_back({{"edge", s.edge},
                     {"faces", s.faces},
                     {"length_3d_mm", s.length_mm},
                     {"flat_length_mm", s.flat_mm},
                     {"difference_mm", *hi - *lo}});
  }
  return {{"file", model.path}, {"faces", faces}, {"joins", joins}, {"seams", seams}};
}

void print_cad_summary(std::ostream& out, const CadFlattening& f) {
  for (const CadFaceResult& r : f.faces) {
    out << "  face " << r.face << " (" << r.kind << "): ";
    if (r.join >= 0)
      out << "joined (join " << r.join << ")";
    else
      out << r.num_charts << " chart(s)";
    if (r.trimmed())
      out << ", trimmed (" << r.outside_quads << " quads outside, " << r.crossed_quads
          << " clipped to the trim), outline " << r.outline_mm << " mm in 3D, " << r.flat_outline_mm
          << " mm flat, the clipped triangles within " << r.outline_gap_mm << " mm of it";
    out << "\n";
  }
  for (size_t k = 0; k < f.joins.size(); ++k) {
    const CadJoin& j = f.joins[k];
    out << "  join " << k << " (faces";
    for (int x : j.faces) out << " " << x;
    out << "): " << j.num_charts << " chart(s), welded along edge(s)";
    for (int e : j.joined_edges) out << " " << e;
    out << "; " << j.open_edges.size() << " seam(s) remain inside it";
    for (size_t e = 0; e < j.open_edges.size(); ++e) out << (e ? ", " : ": edge ") << j.open_edges[e];
    if (!j.disc)
      out << "; no disc (" << j.boundary_loops << " boundary loop(s), Euler characteristic " << j.euler_characteristic
          << ")";
    out << "\n";
  }
  for (const CadSeam& s : f.seams) {
    out << "  seam edge " << s.edge << " (faces";
    for (int k : s.faces) out << " " << k;
    out << "): 3D " << s.length_mm << " mm, flat";
    for (double l : s.flat_mm) out << " " << l;
    out << " mm\n";
  }
}

}  // namespace unfurl::cli
