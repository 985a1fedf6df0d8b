#include "core/cad/read_cad_model.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <Bnd_Box.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <Extrema_ExtPC.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <Geom2d_Curve.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/cad/occt_surface.h"
#include "core/cad/bspline_from_occt.h"
#include "core/cad/mirrored_surface.h"
#include "core/error.h"

namespace unfurl {
namespace {

std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

constexpr int kEdgeSamples = 129;

MatrixX3d sample_edge(const TopoDS_Edge& e) {
  const BRepAdaptor_Curve c(e);
  const double t0 = c.FirstParameter(), t1 = c.LastParameter();
  MatrixX3d P(kEdgeSamples, 3);
  for (int k = 0; k < kEdgeSamples; ++k) {
    const gp_Pnt p = c.Value(t0 + (t1 - t0) * k / (kEdgeSamples - 1));
    P.row(k) << p.X(), p.Y(), p.Z();
  }
  if (e.Orientation() == TopAbs_REVERSED) P = P.colwise().reverse().eval();
  return P;
}

constexpr int kPcurveSamples = 4097;

/// The p-curve of `e` on `face` in (u,v): its chords are within 3e-7 of a circle's radius of it.
MatrixX2d sample_pcurve(const TopoDS_Edge& e, const TopoDS_Face& face) {
  double t0 = 0, t1 = 0;
  const opencascade::handle<Geom2d_Curve> c = BRep_Tool::CurveOnSurface(e, face, t0, t1);
  if (c.IsNull()) return {};
  MatrixX2d P(kPcurveSamples, 2);
  for (int k = 0; k < kPcurveSamples; ++k) {
    const gp_Pnt2d p = c->Value(t0 + (t1 - t0) * k / (kPcurveSamples - 1));
    P.row(k) << p.X(), p.Y();
  }
  return P;
}

/// Silences Open CASCADE's own messages on standard output (the CLI may write a mesh there).
void quiet_occt() {
  const opencascade::handle<Message_Messenger>& m = Message::DefaultMessenger();
  m->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
}

TopoDS_Shape read_shape(const std::string& path, bool step) {
  quiet_occt();
  if (step) {
    STEPControl_Reader r;
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw InvalidInput(error_message(path, "not a readable STEP file (no ISO-10303-21 data section parsed)"));
    if (r.NbRootsForTransfer() == 0) throw InvalidInput(error_message(path, "the STEP file has no entity that makes a shape"));
    r.TransferRoots();
    return r.OneShape();
  }
  IGESControl_Reader r;
  if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw InvalidInput(error_message(path, "not a readable IGES file (no start, global and directory sections parsed)"));
  if (r.NbRootsForTransfer() == 0) throw InvalidInput(error_message(path, "the IGES file has no entity that makes a shape"));
  r.TransferRoots();
  // IGES stores faces as separate trimmed surfaces: sewing them (within 1e-6 of the model's size)
  // restores the edges they share, the seams between their charts.
  const TopoDS_Shape faces = r.OneShape();
  if (faces.IsNull()) return faces;
  Bnd_Box box;
  BRepBndLib::Add(faces, box);
  if (box.IsVoid()) return faces;
  BRepBuilderAPI_Sewing sew(1e-6 * std::sqrt(box.SquareExtent()));
  sew.Add(faces);
  sew.Perform();
  return sew.SewedShape();
}

CadFace read_face(const std::string& path, const TopoDS_Face& face, int index,
                  const TopTools_IndexedMapOfShape& shared_edges) {
  CadFace f;
  f.index = index;
  opencascade::handle<Geom_Surface> s = BRep_Tool::Surface(face);
  if (s.IsNull()) throw InvalidInput(error_message(path, "face " + std::to_string(index) + " has no surface"));
  f.kind = surface_kind(s);
  ParamDomain d;
  BRepTools::UVBounds(face, d.u0, d.u1, d.v0, d.v1);
  if (!(d.u1 > d.u0) || !(d.v1 > d.v0) || !std::isfinite(d.u0 + d.u1 + d.v0 + d.v1))
    throw InvalidInput(error_message(path, "face " + std::to_string(index) + " (" + f.kind + ") has an empty (u,v) domain"));
  const double eps = 1e-9;
  d.periodic_u = s->IsUPeriodic() && std::abs(d.u1 - d.u0 - s->UPeriod()) < eps * s->UPeriod();
  d.periodic_v = s->IsVPeriodic() && std::abs(d.v1 - d.v0 - s->VPeriod()) < eps * s->VPeriod();
  const std::string name = std::filesystem::path(path).filename().string() + " face " + std::to_string(index);
  f.surface = bspline_from_occt(name, s, d);
  if (!f.surface) f.surface = std::make_shared<OcctSurface>(name, s, d);
  auto classifier = std::make_shared<BRepTopAdaptor_FClass2d>(face, 1e-9 * std::max(d.u1 - d.u0, d.v1 - d.v0));
  f.inside = [classifier](double u, double v) {
    const TopAbs_State st = classifier->Perform(gp_Pnt2d(u, v), Standard_False);
    return st == TopAbs_IN || st == TopAbs_ON;
  };
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    if (BRep_Tool::Degenerated(e) || BRep_Tool::IsClosed(e, face)) continue;  // a pole; the seam of a closed surface
    CadBoundaryEdge b;
    b.model_edge = shared_edges.FindIndex(e) - 1;
    b.points = sample_edge(e);
    f.boundary.push_back(std::move(b));
    f.trim_uv.push_back(sample_pcurve(e, face));
  }
  if (face.Orientation() == TopAbs_REVERSED) {  // the outside is on the side of -x_u x x_v: mirror u
    f.reversed = true;
    auto mirrored = std::make_shared<MirroredUSurface>(f.surface);
    f.surface = mirrored;
    f.inside = [classifier, mirrored](double u, double v) {
      const TopAbs_State st = classifier->Perform(gp_Pnt2d(mirrored->mirror(u), v), Standard_False);
      return st == TopAbs_IN || st == TopAbs_ON;
    };
    for (MatrixX2d& P : f.trim_uv)
      for (Eigen::Index k = 0; k < P.rows(); ++k) P(k, 0) = mirrored->mirror(P(k, 0));
  }
  return f;
}

/// The nearest point of the edge's curve to p: the extrema inside its range and its two ends.
std::function<CadEdgePoint(const Eigen::Vector3d&)> edge_nearest(const TopoDS_Edge& e) {
  auto c = std::make_shared<BRepAdaptor_Curve>(e);
  return [c](const Eigen::Vector3d& p) {
    const double t0 = c->FirstParameter(), t1 = c->LastParameter();
    const gp_Pnt q(p.x(), p.y(), p.z());
    double best_t = t0, best_d2 = q.SquareDistance(c->Value(t0));
    if (const double d2 = q.SquareDistance(c->Value(t1)); d2 < best_d2) {
      best_t = t1;
      best_d2 = d2;
    }
    const Extrema_ExtPC ext(q, *c, t0, t1);
    if (ext.IsDone())
      for (int k = 1; k <= ext.NbExt(); ++k)
        if (ext.IsMin(k) && ext.SquareDistance(k) < best_d2) {
          best_d2 = ext.SquareDistance(k);
          best_t = ext.Point(k).Parameter();
        }
    return CadEdgePoint{.t = (best_t - t0) / (t1 - t0), .distance_mm = std::sqrt(best_d2)};
  };
}

std::string contents_text(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape edges, vertices;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  std::ostringstream os;
  os << "it has no face to flatten (" << edges.Extent() << " edge(s), " << vertices.Extent()
     << " vertex(es): curves and points are no surface)";
  return os.str();
}

}  // namespace

CadModel read_cad_model(const std::string& path) {
  if (!is_cad_file_name(path)) throw InvalidInput(error_message(path, "not a CAD file name (.step, .stp, .iges, .igs)"));
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw IoError(error_message(path, "cannot open"));
    if (probe.peek() == std::ifstream::traits_type::eof()) throw InvalidInput(error_message(path, "the file is empty"));
  }
  const bool step = lower_extension(path) == ".step" || lower_extension(path) == ".stp";
  CadModel m;
  m.path = path;
  try {
    const TopoDS_Shape shape = read_shape(path, step);
    if (shape.IsNull()) throw InvalidInput(error_message(path, "the file transfers to no shape"));
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    if (faces.IsEmpty()) throw InvalidInput(error_message(path, contents_text(shape)));
    TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
    TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
    TopTools_IndexedMapOfShape shared;  // edges of two or more distinct faces, in model order
    std::vector<std::vector<int>> shared_faces;
    for (int k = 1; k <= edge_faces.Extent(); ++k) {
      const TopoDS_Edge& e = TopoDS::Edge(edge_faces.FindKey(k));
      if (BRep_Tool::Degenerated(e)) continue;
      std::vector<int> on;
      for (const TopoDS_Shape& f : edge_faces.FindFromIndex(k)) {
        const int fi = faces.FindIndex(f) - 1;
        if (fi >= 0 && std::find(on.begin(), on.end(), fi) == on.end()) on.push_back(fi);
      }
      if (on.size() < 2) continue;
      std::sort(on.begin(), on.end());
      shared.Add(e);
      shared_faces.push_back(on);
    }
    for (int k = 1; k <= faces.Extent(); ++k) m.faces.push_back(read_face(path, TopoDS::Face(faces(k)), k - 1, shared));
    for (int k = 1; k <= shared.Extent(); ++k) {
      const TopoDS_Edge& e = TopoDS::Edge(shared(k));
      CadEdge ce;
      ce.index = k - 1;
      ce.faces = shared_faces[static_cast<size_t>(k - 1)];
      ce.points = sample_edge(e);
      ce.length_mm = GCPnts_AbscissaPoint::Length(BRepAdaptor_Curve(e));
      ce.tolerance_mm = BRep_Tool::Tolerance(e);
      ce.nearest = edge_nearest(e);
      m.edges.push_back(std::move(ce));
    }
  } catch (const Standard_Failure& e) {
    throw InvalidInput(error_message(path, std::string("Open CASCADE failed: ") + e.GetMessageString()));
  }
  return m;
}

}  // namespace unfurl
