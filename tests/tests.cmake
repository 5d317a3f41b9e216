# Each area registers its tests in its own fragment (one owner per fragment).
foreach(area unit util optics scene render cli image povray reference report hardcases badinput fuzz effects cost golden install layering faults mpi polarization nff gpu mutation dispersion spd)
  include(${CMAKE_CURRENT_LIST_DIR}/${area}/tests.cmake OPTIONAL)
endforeach()
