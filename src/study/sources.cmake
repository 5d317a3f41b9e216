# study: the cost study (accuracy against time), called as a function by
# `glint cost` and by `glint report --cost`.
set(GLINT_STUDY_SOURCES
  ${GLINT_SOURCE_DIR}/study/cost.c
  ${GLINT_SOURCE_DIR}/study/cost_conclude.c
  ${GLINT_SOURCE_DIR}/study/cost_files.c)
