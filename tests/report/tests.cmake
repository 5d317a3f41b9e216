# glint report (src/report/, `glint report`): the documents on a small scene
# directory, and the page in headless Chromium. Both run POV-Ray (label reference).
glint_add_script_test(NAME report_cli LABELS cli reference TIMEOUT 300
  SCRIPT tests/report/test_report_cli.sh)
glint_add_script_test(NAME report_browser LABELS cli reference external TIMEOUT 300
  SCRIPT tests/report/test_report_browser.sh)
# exit 77: Chromium is not installed
set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77)
glint_add_test(NAME report_unit LABELS unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_report_unit.c)
# The SPD scenes in the report (SCENES/spd/NAME.nff, src/report/spd.h): tetra-1
# on the default bar, gears-1 on its named deviation's own limits, gears-1's
# file under an unknown name failing the default bar. ~10 s; skips without POV-Ray.
glint_add_script_test(NAME report_spd LABELS cli reference TIMEOUT 300
  SCRIPT tests/report/test_report_spd.sh)
set_tests_properties(report_spd PROPERTIES SKIP_RETURN_CODE 77)
# The DoLP and AoLP images of a Stokes scene (src/report/polar.h): known Stokes
# pixels, and scenes/brewster.yaml at 41 x 31 against the closed form per pixel.
glint_add_test(NAME report_polar LABELS unit polarization
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_report_polar.c)
# glint report --glsl (src/report/glsl.h): fp32 and fp64 against the C tracer per
# scene with the effects the differing pixels involve, refused scenes with their
# reason; and the attribution of the pixels that differ from POV-Ray. ~15 s; skips
# without POV-Ray or OpenGL 4.5.
glint_add_script_test(NAME report_glsl LABELS glsl reference TIMEOUT 300
  SCRIPT tests/report/test_report_glsl.sh)
set_tests_properties(report_glsl PROPERTIES SKIP_RETURN_CODE 77)
