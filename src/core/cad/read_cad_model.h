#pragma once
/// Reading a STEP (.step, .stp) or IGES (.iges, .igs) file through Open CASCADE into a CadModel
/// (cad_model.h): every face of the file's shapes becomes a parametric surface with its exact
/// derivatives (B-spline, rational NURBS and the analytic planes, cylinders, cones, spheres and
/// tori alike), its trim test and its boundary; edges shared by faces become seams.
#include <string>

#include "core/cad/cad_file_name.h"
#include "core/cad/cad_model.h"

namespace unfurl {

/// Reads the model of `path`. Throws IoError "PATH: cannot open" for a missing or unreadable file,
/// InvalidInput "PATH: REASON" (one line) for a file that is not STEP or IGES, has no entity that
/// transfers to a shape, has no face (naming what it holds instead: edges, vertices), or a face
/// without a surface (naming the face).
CadModel read_cad_model(const std::string& path);

}  // namespace unfurl
