# Shared by the GL-running tests of tests/gpu: skip (exit 77) with the reason when
# this machine has no usable OpenGL 4.5 (libEGL, Mesa's drivers), or when the build
# is sanitized (see tests/gpu/tests.cmake: Mesa's llvmpipe under ASan).
gl_skip_unless_available() {
  local tmp=$1
  if [ "${GLINT_SANITIZE:-OFF}" = ON ]; then
    echo "SKIP: the GL-running tests do not run under the sanitizers (tests/gpu/tests.cmake)"
    exit 77
  fi
  "$glint" render "$root/scenes/course-spheres.yaml" --width 8 --height 8 --depth 0 \
    --backend glsl -o "$tmp/probe.exr" 2>"$tmp/probe.err"
  local rc=$?
  if [ $rc -ne 0 ] && grep -q "OpenGL 4.5 is not available" "$tmp/probe.err"; then
    echo "SKIP: $(cat "$tmp/probe.err")"
    exit 77
  fi
  if [ $rc -ne 0 ]; then echo "FAIL: the GL probe render: $(cat "$tmp/probe.err")"; exit 1; fi
}
