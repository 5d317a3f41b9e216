# The GLSL back end (src/gpu): label glsl.
glint_add_script_test(NAME glsl_validate LABELS glsl SCRIPT tests/gpu/test_glsl_validate.sh
  TIMEOUT 120)
set_tests_properties(glsl_validate PROPERTIES SKIP_RETURN_CODE 77)
# The GL-running tests run under ASan+UBSan with LeakSanitizer too, with Mesa and the
# image bridges dlopen'ed and no suppression. They were skipped there while gcc 12's
# LeakSanitizer crashed now and then on the dynamic TLS of dlopen'ed libraries; the
# cause, a heuristic of the runtime's __tls_get_addr interceptor, is off in every
# sanitized executable (src/util/sanitizer_options.c). -DGLINT_GPU_SKIP_SANITIZED=ON
# skips them there (77, "sanitized build").
option(GLINT_GPU_SKIP_SANITIZED "Skip the GL-running tests in sanitizer builds" OFF)
if(GLINT_SANITIZE AND GLINT_GPU_SKIP_SANITIZED)
  set(GLINT_GPU_SANITIZE ON)
else()
  set(GLINT_GPU_SANITIZE OFF)
endif()
glint_add_script_test(NAME glsl_render LABELS glsl SCRIPT tests/gpu/test_glsl_render.sh
  TIMEOUT 300)
set_tests_properties(glsl_render PROPERTIES SKIP_RETURN_CODE 77)
set_property(TEST glsl_render APPEND PROPERTY ENVIRONMENT GLINT_SANITIZE=${GLINT_GPU_SANITIZE})
glint_add_test(NAME glsl_numerics LABELS glsl SOURCES tests/gpu/test_gpu_numerics.c TIMEOUT 300)
set_tests_properties(glsl_numerics PROPERTIES SKIP_RETURN_CODE 77)
set_property(TEST glsl_numerics APPEND PROPERTY ENVIRONMENT GLINT_SANITIZE=${GLINT_GPU_SANITIZE})
# The C tracer's per-pixel effects mask (render/effects_mask.h), the attribution the
# GLSL checks use: runs everywhere, sanitizers included.
glint_add_test(NAME effects_mask LABELS glsl unit SOURCES tests/gpu/test_effects_mask.c TIMEOUT 120)
# glint check-shader: the correct port of examples/shaders passes, each classic mistake
# fails with its effect first, compile errors, time limit, unsupported scenes.
glint_add_script_test(NAME check_shader LABELS glsl SCRIPT tests/gpu/test_check_shader.sh
  TIMEOUT 600)
set_tests_properties(check_shader PROPERTIES SKIP_RETURN_CODE 77)
set_property(TEST check_shader APPEND PROPERTY ENVIRONMENT GLINT_SANITIZE=${GLINT_GPU_SANITIZE})
# glint cost --knobs backend: the GLSL rows (absent with the reason where they cannot run).
glint_add_script_test(NAME cost_backend LABELS glsl SCRIPT tests/gpu/test_cost_backend.sh
  TIMEOUT 300)
set_property(TEST cost_backend APPEND PROPERTY ENVIRONMENT GLINT_SANITIZE=${GLINT_GPU_SANITIZE})
