#!/usr/bin/env bash
# Installs the Debian packages glint builds, tests and reports with. Idempotent: it
# asks apt only for what is missing. Needs root (or sudo) on Debian 12.
# Usage: scripts/install-deps.sh [--bench]
#   --bench  also the benchmark-only packages (Embree 3 for bench/peer_embree/,
#            Tachyon for bench/spd.sh);
#            the normal build, the tests and CI never need them.
set -euo pipefail

packages=(
  cmake make gcc g++ pkg-config
  libopenimageio-dev openimageio-tools   # image reading, compare, heat maps, idiff
  libopencolorio-dev                     # display transform for PNG output
  libopenexr-dev                         # EXR output (OpenEXR's C library, OpenEXRCore)
  libpng-dev                             # PNG output
  libyaml-dev                            # scene files
  libcmocka-dev                          # unit tests
  libjansson-dev                         # every JSON file glint writes and reads
  libmpfr-dev libgmp-dev                 # high-precision Fresnel references
  gnuplot-nox                            # plots
  povray                                 # POV-Ray 3.7 reference renders
  clang libclang-rt-14-dev               # libFuzzer harnesses
  chromium                               # headless check of the HTML report
  fonts-dejavu-core                      # labels in heat-map legends
  python3                                # small helpers in tests
  universal-ctags                        # scripts/longest-functions.sh
  gcovr                                  # scripts/coverage.sh
  libopenmpi-dev openmpi-bin             # glint-mpi (render over MPI ranks) and its tests
  libegl1 libegl-mesa0 libgl1-mesa-dri   # GLSL back end: EGL, Mesa's llvmpipe (run time)
  libegl-dev libgl-dev                   # ... the EGL/GL development files
  glslang-tools                          # glslangValidator: tests compile glint glsl output
)

if [ "${1:-}" = "--bench" ]; then
  packages+=(libembree-dev bc)          # the Embree peer; bench/run.sh's arithmetic
  packages+=(tachyon-bin-nox)           # bench/spd.sh: Tachyon, the NFF-reading peer
elif [ $# -gt 0 ]; then
  echo "usage: scripts/install-deps.sh [--bench]" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present."
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done."
