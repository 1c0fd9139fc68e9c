# Sourced by the other scripts: the Debian 12 packages bimesh needs, installed only when missing.

BIMESH_BUILD_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config
  qt6-base-dev qt6-3d-dev qt6-charts-dev libqt6opengl6-dev qt6-tools-dev qt6-l10n-tools
  libopenmesh-dev libeigen3-dev libvtk9-dev libtbb-dev nlohmann-json3-dev libcli11-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev libgl-dev
)
# Tests: the independent judge's Python packages, meshio/gmsh/tetgen for interoperability, FreeSASA
# for molecular surface areas, an X server with Mesa's software OpenGL for the GUI tests, and
# dpkg-dev, file and desktop-file-utils for the packaging tests (cpack -G DEB, dpkg-shlibdeps).
BIMESH_TEST_PACKAGES=(
  python3 python3-numpy python3-scipy python3-meshio python3-vtk9 gmsh tetgen freesasa
  xvfb xauth libgl1-mesa-dri libglx-mesa0 imagemagick
  dpkg-dev file desktop-file-utils
)

bimesh_install_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
}

# Configures (once) and builds the default preset in ./build.
bimesh_build() {
  cd "$(dirname "${BASH_SOURCE[0]}")/.."
  [ -f build/CMakeCache.txt ] || cmake --preset default
  cmake --build build --parallel "$(nproc)"
}
