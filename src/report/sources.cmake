# report.c and friends: the reference-diff report; figures.c: the optics figures
# shared with `glint curves --plot`.
set(GLINT_REPORT_SOURCES
  ${GLINT_SOURCE_DIR}/report/report.c
  ${GLINT_SOURCE_DIR}/report/report_write.c
  ${GLINT_SOURCE_DIR}/report/report_json.c
  ${GLINT_SOURCE_DIR}/report/validation.c
  ${GLINT_SOURCE_DIR}/report/curves.c
  ${GLINT_SOURCE_DIR}/report/figures.c)
