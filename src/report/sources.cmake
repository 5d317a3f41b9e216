# report.c and friends: the reference-diff report (spd.c: the SPD scenes' deviations;
# polar*.c: DoLP/AoLP images and closed forms; glsl.c: the GLSL rows; report_attr.c:
# where differing pixels are); figures.c: the optics figures shared with
# `glint curves --plot`.
glint_module_sources(GLINT_REPORT_SOURCES report report.c report_write.c report_json.c
  validation.c curves.c experiments.c figures.c spd.c polar.c
  polar_table.c polar_pile.c glsl.c report_attr.c)
