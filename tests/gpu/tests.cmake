# The GLSL back end (src/gpu): label glsl.
glint_add_script_test(NAME glsl_validate LABELS glsl SCRIPT tests/gpu/test_glsl_validate.sh
  TIMEOUT 120)
set_tests_properties(glsl_validate PROPERTIES SKIP_RETURN_CODE 77)
