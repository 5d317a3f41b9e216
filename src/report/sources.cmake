# report.c and friends: the reference-diff report; cost.c: the accuracy-vs-time study.
set(GLINT_REPORT_SOURCES
  ${GLINT_SOURCE_DIR}/report/report.c
  ${GLINT_SOURCE_DIR}/report/report_write.c
  ${GLINT_SOURCE_DIR}/report/validation.c
  ${GLINT_SOURCE_DIR}/report/curves.c
  ${GLINT_SOURCE_DIR}/report/plot.c
  ${GLINT_SOURCE_DIR}/report/textbuf.c
  ${GLINT_SOURCE_DIR}/report/cost.c)
