# glint benchmarks: build targets, not ctest tests (bench/run.sh builds Release,
# runs them and writes bench/results/*.csv; bench/README.md has the latest table).

# The Fresnel benchmark measures errors against the MPFR reference of the
# validation suites: link it (the validation library when the suites are built,
# else the reference source alone), never a copy of it.
if(TARGET glint_validation)
  set(GLINT_BENCH_REF glint_validation)
else()
  add_library(glint_bench_ref STATIC ${CMAKE_CURRENT_LIST_DIR}/../validation/ref_mpfr.c)
  target_include_directories(glint_bench_ref PUBLIC ${CMAKE_CURRENT_LIST_DIR}/../validation)
  target_link_libraries(glint_bench_ref PUBLIC glintlib ${MPFR_LIBRARY} ${GMP_LIBRARY})
  glint_target_flags(glint_bench_ref)
  set(GLINT_BENCH_REF glint_bench_ref)
endif()

add_executable(bench_fresnel ${CMAKE_CURRENT_LIST_DIR}/bench_fresnel.c)
target_link_libraries(bench_fresnel PRIVATE glintlib ${GLINT_BENCH_REF})
glint_target_flags(bench_fresnel)

add_executable(bench_render ${CMAKE_CURRENT_LIST_DIR}/bench_render.c)
target_link_libraries(bench_render PRIVATE glintlib)
glint_target_flags(bench_render)

# The Embree peer (bench only, opt-in: -DGLINT_BENCH_EMBREE=ON; bench/run.sh sets it).
option(GLINT_BENCH_EMBREE "Build the Embree 3 peer of the speed benchmark (needs libembree-dev)" OFF)
if(GLINT_BENCH_EMBREE)
  include(${CMAKE_CURRENT_LIST_DIR}/peer_embree/peer.cmake)
endif()
