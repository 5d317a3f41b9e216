# Polarization (render.polarization: stokes): loader, effect, Stokes renders.
# The closed-form checks are validation/suite_polarization.c (label validation).
glint_add_test(NAME polarization_stokes_trace LABELS unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_stokes_trace.c)
