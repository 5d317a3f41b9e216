# util: status and errors, files and atomic writes, the image type, the clock,
# processes, JSON, names of enum values, the progress line, text buffers and
# gnuplot plots.
set(GLINT_UTIL_SOURCES
  ${GLINT_SOURCE_DIR}/util/error.c
  ${GLINT_SOURCE_DIR}/util/fileio.c
  ${GLINT_SOURCE_DIR}/util/image.c
  ${GLINT_SOURCE_DIR}/util/clock.c
  ${GLINT_SOURCE_DIR}/util/names.c
  ${GLINT_SOURCE_DIR}/util/process.c
  ${GLINT_SOURCE_DIR}/util/progress.c
  ${GLINT_SOURCE_DIR}/util/json.c
  ${GLINT_SOURCE_DIR}/util/textbuf.c
  ${GLINT_SOURCE_DIR}/util/plot.c)
