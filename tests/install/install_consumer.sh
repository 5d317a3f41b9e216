#!/usr/bin/env bash
# Installs the build into a temporary prefix (cmake --install) and builds a small
# consumer program (tests/install/consumer) against it twice: with CMake's
# find_package(glint) and with pkg-config. Both must run, print what the glint
# command prints for the same optics inputs, and load and render a tiny scene. Nothing of the source or build tree
# is on the consumer's include or library path: only the installed prefix.
set -euo pipefail
: "${GLINT_BUILD_DIR:?}" "${GLINT_SOURCE_ROOT:?}" "${GLINT_EXE:?}"
here="$GLINT_SOURCE_ROOT/tests/install"
tmp="$(mktemp -d /tmp/glint_install.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
fail() { echo "FAIL: $*"; exit 1; }

# ---- install -----------------------------------------------------------------
cmake --install "$GLINT_BUILD_DIR" --prefix "$prefix" >"$tmp/install.log" ||
  { cat "$tmp/install.log"; fail "cmake --install failed"; }
libdir="$(dirname "$(find "$prefix" -name libglint.a | head -n 1)")"
[ -f "$libdir/libglint.a" ] || fail "libglint.a was not installed"
for f in glint.h error.h vec3.h optics.h image.h scene.h render.h; do
  [ -f "$prefix/include/glint/$f" ] || fail "include/glint/$f was not installed"
done
[ -f "$libdir/pkgconfig/glint.pc" ] || fail "glint.pc was not installed"
[ -f "$libdir/cmake/glint/glintConfig.cmake" ] || fail "glintConfig.cmake was not installed"
# only public headers: nothing of src/ (util/, optics/, ...) is installed
if find "$prefix/include" -mindepth 1 -maxdepth 1 ! -name glint | grep -q .; then
  fail "headers other than include/glint/ were installed"
fi

# ---- what the consumer must print (the glint command, same inputs) ----------------
# `glint fresnel` prints n1,n2,theta_i_deg,cos_i,theta_t_deg,cos_t,tir,rs,rp,r,t,...
row="$("$GLINT_EXE" fresnel --n1 1 --n2 1.5 --theta-i-deg 30 | tail -n 1)"
want_r="$(echo "$row" | cut -d, -f10)"
want_t="$(echo "$row" | cut -d, -f11)"

check_output() { # name binary
  local out
  out="$("$2")" || fail "$1: the consumer exited with $?"
  echo "$1: $out" | tr '\n' ' '; echo
  got_r="$(echo "$out" | awk '$1 == "fresnel" {print $2}')"
  got_t="$(echo "$out" | awk '$1 == "fresnel" {print $3}')"
  # %.17g on both sides: the same double prints the same text
  awk -v a="$got_r" -v b="$want_r" 'BEGIN { exit !(a + 0 == b + 0) }' ||
    fail "$1: R = $got_r, glint fresnel says $want_r"
  awk -v a="$got_t" -v b="$want_t" 'BEGIN { exit !(a + 0 == b + 0) }' ||
    fail "$1: T = $got_t, glint fresnel says $want_t"
  # 60 degrees out of glass 1.5 is past the critical angle (41.8): TIR, mirror direction
  echo "$out" | awk '$1 == "refract_n" { exit !($5 == 1 && $3 > 0) }' ||
    fail "$1: glint_refract_n did not report total internal reflection"
  # the 4 x 3 render: the corner sees the background exactly, the centre the
  # red sphere (lit: red above the ambient 0.1, green and blue at it)
  echo "$out" | awk '$1 == "render" { exit !($2 == 4 && $3 == 3 && $4 == 0.25 && $5 == 0.5 &&
                                           $6 == 0.75 && $7 > 0.2 && $8 < $7 && $9 < $7) }' ||
    fail "$1: the tiny render is not 4 x 3 with the background in the corner and the sphere in the centre"
}

# ---- find_package(glint) ---------------------------------------------------------
cmake -S "$here/consumer" -B "$tmp/build-cmake" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$tmp/cmake.log" 2>&1 ||
  { cat "$tmp/cmake.log"; fail "find_package(glint) failed"; }
cmake --build "$tmp/build-cmake" >"$tmp/build.log" 2>&1 ||
  { cat "$tmp/build.log"; fail "the consumer did not build with find_package(glint)"; }
check_output find_package "$tmp/build-cmake/consumer"

# ---- pkg-config --------------------------------------------------------------------
export PKG_CONFIG_PATH="$libdir/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
pkg-config --exists glint || fail "pkg-config does not find glint.pc"
# shellcheck disable=SC2046
cc -std=c11 -o "$tmp/consumer-pc" "$here/consumer/main.c" $(pkg-config --cflags --libs glint) ||
  fail "the consumer did not build with pkg-config ($(pkg-config --cflags --libs glint))"
check_output pkg-config "$tmp/consumer-pc"
echo "install: the installed glint builds and runs a consumer with find_package and pkg-config"
