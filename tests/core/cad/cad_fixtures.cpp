#include "cad_fixtures.h"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <GeomConvert.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <gp_Ax3.hxx>
#include <GeomAbs_SurfaceType.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Geom2d_Circle.hxx>
#include <Geom2d_Ellipse.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>
#include <Geom_BSplineSurface.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Writer.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace unfurl::test {

namespace {
void quiet() { Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream)); }
}  // namespace

void write_step(const TopoDS_Shape& shape, const std::string& path) {
  quiet();
  STEPControl_Writer w;
  ASSERT_EQ(w.Transfer(shape, STEPControl_AsIs), IFSelect_RetDone) << path;
  ASSERT_EQ(w.Write(path.c_str()), IFSelect_RetDone) << path;
}

void write_iges(const TopoDS_Shape& shape, const std::string& path) {
  quiet();
  IGESControl_Controller::Init();
  IGESControl_Writer w("MM", 0);
  ASSERT_TRUE(w.AddShape(shape)) << path;
  w.ComputeModel();
  ASSERT_TRUE(w.Write(path.c_str())) << path;
}

TopoDS_Shape cylinder_solid(double r, double h) { return BRepPrimAPI_MakeCylinder(r, h).Shape(); }

TopoDS_Shape box_solid(double a, double b, double c) { return BRepPrimAPI_MakeBox(a, b, c).Shape(); }

TopoDS_Shape cone_solid(double r, double h) { return BRepPrimAPI_MakeCone(r, 0, h).Shape(); }

TopoDS_Shape trimmed_bspline_patch(double R, double L, double rho) {
  const int n = 21;
  TColgp_Array2OfPnt pts(1, n, 1, n);
  for (int a = 1; a <= n; ++a)
    for (int b = 1; b <= n; ++b) {
      const double s = L * (a - 1) / (n - 1), t = L * (b - 1) / (n - 1);
      pts(a, b) = gp_Pnt(R * std::sin(s / R), t, R * std::cos(s / R));
    }
  const opencascade::handle<Geom_BSplineSurface> surface =
      GeomAPI_PointsToBSplineSurface(pts, 3, 8, GeomAbs_C2, 1e-7).Surface();
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  surface->Bounds(u0, u1, v0, v1);
  const gp_Pnt2d centre(0.5 * (u0 + u1), 0.5 * (v0 + v1));
  const opencascade::handle<Geom2d_Circle> circle = new Geom2d_Circle(gp_Ax2d(centre, gp_Dir2d(1, 0)), rho * (u1 - u0));
  TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(circle, surface).Edge();
  BRepLib::BuildCurves3d(edge);
  const TopoDS_Wire wire = BRepBuilderAPI_MakeWire(edge).Wire();
  TopoDS_Face face = BRepBuilderAPI_MakeFace(surface, wire, Standard_True).Face();
  BRepLib::BuildCurves3d(face);
  return face;
}

TopoDS_Shape nurbs_cylinder_face(double r, double h, double angle) {
  const opencascade::handle<Geom_Surface> c = new Geom_CylindricalSurface(gp_Ax3(), r);
  const opencascade::handle<Geom_Surface> t = new Geom_RectangularTrimmedSurface(c, 0.0, angle, 0.0, h);
  const opencascade::handle<Geom_BSplineSurface> b = GeomConvert::SurfaceToBSplineSurface(t);
  return BRepBuilderAPI_MakeFace(b, 1e-7).Face();
}

TopoDS_Shape plane_disc(double r) {
  const gp_Circ c(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), r);
  const TopoDS_Wire wire = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(c).Edge()).Wire();
  return BRepBuilderAPI_MakeFace(gp_Pln(gp_Ax3()), wire, Standard_True).Face();
}

TopoDS_Shape cylinder_face_trimmed_to_develop_a_circle(double R, double a) {
  const opencascade::handle<Geom_Surface> surface = new Geom_CylindricalSurface(gp_Ax3(), R);
  const opencascade::handle<Geom2d_Ellipse> ellipse =
      new Geom2d_Ellipse(gp_Ax2d(gp_Pnt2d(std::numbers::pi, 2 * a), gp_Dir2d(0, 1)), a, a / R);
  TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(ellipse, surface).Edge();
  BRepLib::BuildCurves3d(edge);
  const TopoDS_Wire wire = BRepBuilderAPI_MakeWire(edge).Wire();
  TopoDS_Face face = BRepBuilderAPI_MakeFace(surface, wire, Standard_True).Face();
  BRepLib::BuildCurves3d(face);
  return face;
}

TopoDS_Shape half_cylinder_with_top(double r, double h) {
  const TopoDS_Shape solid = BRepPrimAPI_MakeCylinder(r, h, std::numbers::pi).Shape();
  TopoDS_Face lateral, top;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    const GeomAdaptor_Surface s(BRep_Tool::Surface(f));
    if (s.GetType() == GeomAbs_Cylinder) lateral = f;
    if (s.GetType() == GeomAbs_Plane && std::abs(s.Plane().Location().Z() - h) < 1e-9 &&
        std::abs(s.Plane().Axis().Direction().Z()) > 0.5)
      top = f;
  }
  BRep_Builder b;
  TopoDS_Shell shell;
  b.MakeShell(shell);
  b.Add(shell, lateral);
  b.Add(shell, top);
  return shell;
}

TopoDS_Shape split_cylinder(double r, double h) {
  const opencascade::handle<Geom_Surface> c = new Geom_CylindricalSurface(gp_Ax3(), r);
  BRepBuilderAPI_Sewing sew(1e-6 * r);
  sew.Add(BRepBuilderAPI_MakeFace(c, 0.0, std::numbers::pi, 0.0, h, 1e-7).Face());
  sew.Add(BRepBuilderAPI_MakeFace(c, std::numbers::pi, 2 * std::numbers::pi, 0.0, h, 1e-7).Face());
  sew.Perform();
  return sew.SewedShape();
}

}  // namespace unfurl::test
