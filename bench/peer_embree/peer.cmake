# The Embree peer of the speed benchmark (bench/peer_embree/peer.h). Built only when
# GLINT_BENCH_EMBREE is on and Embree 3 is found (bench/install-deps.sh installs
# Debian's libembree-dev); the normal build and CI never need Embree.
find_package(embree 3 QUIET CONFIG)
if(NOT embree_FOUND)
  message(STATUS "glint bench: Embree 3 not found; peer_embree is not built (run bench/install-deps.sh)")
  return()
endif()
find_package(Threads REQUIRED)
set(PEER_DIR ${CMAKE_CURRENT_LIST_DIR})
add_executable(peer_embree
  ${PEER_DIR}/peer_main.c
  ${PEER_DIR}/peer_scene.c
  ${PEER_DIR}/peer_trace.c
  ${PEER_DIR}/peer_optics.c
  ${PEER_DIR}/peer_geom.c
  ${PEER_DIR}/peer_user.c
  ${PEER_DIR}/peer_builtin.c)
# libglint for glint_scene_load only; Embree for everything the tracer does
target_link_libraries(peer_embree PRIVATE glintlib embree Threads::Threads ${MATH_LIBRARY})
glint_target_flags(peer_embree)
message(STATUS "glint bench: building peer_embree against Embree ${embree_VERSION}")
