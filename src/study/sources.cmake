# study: the cost study (accuracy against time), called as a function by
# `glint cost` and by `glint report --cost`.
glint_module_sources(GLINT_STUDY_SOURCES study cost.c cost_conclude.c cost_files.c
  experiment.c attribution.c)
