#!/usr/bin/env bash
# Installs every build, test and demo dependency of Unfurl from Debian 12 packages.
# Idempotent: safe to run twice. Needs root (or sudo). Non-interactive.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config git ccache
  libeigen3-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libglfw3-dev libglm-dev libimgui-dev libosmesa6-dev libgl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool x11-xserver-utils python3-glad
  # libcgal-dev: the peer of bench/cgal_compare.cpp (never a core dependency); libcgal-demo: its meshes
  libcgal-dev libcgal-demo assimp-testmodels
  clang libclang-rt-14-dev
  libsuitesparse-dev liblbfgspp-dev
  # CHOLMOD (the mesh solvers, lscm_solver.h) factors about twice as fast on OpenBLAS as on the
  # reference BLAS that libsuitesparse-dev pulls in; the serial build keeps it to one thread
  libopenblas0-serial
  # sewing patterns (src/core/pattern): cairo draws SVG and PDF, Clipper offsets the seam allowance
  # and checks the nesting; the tests render them with librsvg and poppler and audit the DXF with ezdxf
  libcairo2-dev libpolyclipping-dev librsvg2-bin poppler-utils python3-ezdxf
  # the glTF export (src/core/io/png_encode.cpp: zlib), checked as third parties see it (tests/js):
  # node runs the Khronos validator and three.js (npm, below), chromium renders three.js headless
  zlib1g-dev nodejs chromium
  # CAD faces from STEP and IGES (src/core/cad, library unfurl_cad): Open CASCADE 7.6
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev libocct-data-exchange-dev
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm: Debian's package, unless the installed nodejs brings its own (NodeSource's does).
command -v npm >/dev/null 2>&1 || dpkg-query -W -f='${Status}' npm 2>/dev/null | grep -q "install ok installed" ||
  missing+=(npm)
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PKGS[@]} packages already installed"
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# The glTF checks' npm packages (tests/js/package.json, versions pinned by package-lock.json) go to
# tests/js/node_modules (ignored by git); the tests run offline afterwards.
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -f "$here/tests/js/node_modules/gltf-validator/package.json" ] || [ ! -f "$here/tests/js/node_modules/three/package.json" ]; then
  echo "setup: npm ci in tests/js (gltf-validator, three)"
  (cd "$here/tests/js" && npm ci --no-audit --no-fund --loglevel=error)
fi
echo "setup: done"
