# report.c and friends: the reference-diff report; cost.c: the accuracy-vs-time study.
set(GLINT_REPORT_SOURCES
  ${GLINT_SOURCE_DIR}/report/report.c
  ${GLINT_SOURCE_DIR}/report/cost.c)
