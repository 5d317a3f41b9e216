cmake_minimum_required(VERSION 3.20)
project(glint VERSION 0.1.0 LANGUAGES C CXX)

# glint: a Whitted ray tracer whose every optical effect is checked.
# Layout and rules: README.md. Sources are listed explicitly in each module's
# sources.cmake; tests register themselves through glint_add_test().

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Under the sanitizers the bridges are dlopen'ed on first use, as in Release (OFF), or
# linked at start-up (ON). Linked, every sanitized glint process pays ~1.17 s of CPU
# to load OpenImageIO's tree (a refused command 0.11 s dlopen'ed; the ASan ctest phase
# ~390 s against ~163 s). ON was the default while gcc 12's LeakSanitizer crashed now
# and then on the dynamic TLS of dlopen'ed libraries ("Tracer caught signal 11", one
# full ASan run in three); src/util/sanitizer_options.c turns off the interceptor whose
# heuristic caused it.
option(GLINT_SANITIZE_LINK_BRIDGES "Under the sanitizers, link the image bridges at start-up" OFF)
option(GLINT_BUILD_TESTS "Build the test and validation suites" ON)
option(GLINT_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
option(GLINT_COVERAGE "Build with gcc --coverage for scripts/coverage.sh (use with Debug)" OFF)

# The compensated optics (src/optics/ddouble.h) use error-free products: one fma
# instruction with -mfma, Dekker's splitting without. Both are exact, so the results
# are bit-identical either way; the instruction only makes them ~2x faster. On by
# default when the build machine's CPU has it (the build runs where it is used).
option(GLINT_FMA "Compile with -mfma when the CPU supports it" ON)
if(GLINT_FMA AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
  file(STRINGS /proc/cpuinfo GLINT_CPU_FLAGS REGEX "^flags" LIMIT_COUNT 1)
  if(GLINT_CPU_FLAGS MATCHES " fma( |$)")
    add_compile_options(-mfma)
    message(STATUS "glint: using the FMA instruction")
  endif()
  # The shape set's vector test (src/geom/shape_set.h) works on four doubles and
  # their four 64-bit masks: AVX has the arithmetic, AVX2 the 256-bit integer
  # operations on the masks. Either way each lane computes the scalar test's bits.
  if(GLINT_CPU_FLAGS MATCHES " avx2( |$)")
    add_compile_options(-mavx2)
    message(STATUS "glint: using AVX2")
  endif()
endif()

# Link-time optimisation: the tracer's hot path crosses files (shapes, optics,
# offsets, media), and only LTO inlines across them. It changes no result: every
# file keeps -fno-fast-math -ffp-contract=off, so inlining moves no rounding.
# libglint.a carries fat objects (machine code beside the LTO form), so programs
# built without LTO, or by another compiler, link it as before.
option(GLINT_LTO "Link-time optimisation for Release builds with GCC" ON)
set(GLINT_USE_LTO OFF)
if(GLINT_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_C_COMPILER_ID STREQUAL "GNU"
   AND NOT GLINT_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT GLINT_USE_LTO LANGUAGES C)
  if(GLINT_USE_LTO)
    message(STATUS "glint: link-time optimisation on")
  endif()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# OpenEXR's C library only (OpenEXRCore): its pkg-config file names the C++
# libraries too, its CMake package has a target for the C one.
find_package(OpenEXR 3.1 CONFIG REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
find_package(OpenMP REQUIRED COMPONENTS C)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MATH_LIBRARY m REQUIRED)

# Warnings of DESIGN.md, scoped to our targets.
set(GLINT_C_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wdouble-promotion
    -Wmissing-prototypes -Wno-sign-conversion)
set(GLINT_CXX_WARNINGS -Wall -Wextra -Wshadow)

function(glint_target_flags target)
  if(GLINT_USE_LTO)
    set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:C>:${GLINT_C_WARNINGS}>
    $<$<COMPILE_LANGUAGE:CXX>:${GLINT_CXX_WARNINGS}>
    # IEEE semantics everywhere: no fast-math, and no silent fma contraction, so
    # the compensated forms in src/optics/ compute what they say. -fno-math-errno
    # changes no value (glint never reads errno after a math function): sqrt
    # becomes the one instruction, without the branch to libm that would set
    # errno for a negative argument.
    -fno-fast-math -ffp-contract=off -fno-math-errno)
  if(GLINT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    get_target_property(kind ${target} TYPE)
    if(kind STREQUAL "EXECUTABLE")
      # the runtime's defaults for this build (the file says which and why)
      target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/util/sanitizer_options.c)
    endif()
  endif()
  if(GLINT_COVERAGE)
    # -O0: every line keeps its own code, so a count means that line ran. The
    # counters are plain (not -fprofile-update=atomic): two render threads may
    # lose an increment of a shared counter, which changes a count but never
    # makes a line that ran read 0, and atomic counters made the stress tests
    # 25x slower (hardcases_nan_stress: 13 s in Release, > 300 s atomic at -O0)
    target_compile_options(${target} PRIVATE --coverage -O0)
    target_link_options(${target} PRIVATE --coverage)
  endif()
endfunction()

set(GLINT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src)
# glint_module_sources(VAR module file...): VAR = the files of src/<module>/, so each
# module's sources.cmake lists its files once, by name.
function(glint_module_sources var module)
  list(TRANSFORM ARGN PREPEND "${GLINT_SOURCE_DIR}/${module}/")
  set(${var} ${ARGN} PARENT_SCOPE)
endfunction()
include(src/util/sources.cmake)
include(src/optics/sources.cmake)
include(src/geom/sources.cmake)
include(src/scene/sources.cmake)
include(src/render/sources.cmake)
include(src/image/sources.cmake)
include(src/gpu/sources.cmake)
include(src/povray/sources.cmake)
include(src/study/sources.cmake)
include(src/report/sources.cmake)
include(src/cli/sources.cmake)

# libglint: everything but main(). Tests and validation link this, not the exe.
add_library(glintlib STATIC
  ${GLINT_UTIL_SOURCES} ${GLINT_OPTICS_SOURCES} ${GLINT_GEOM_SOURCES}
  ${GLINT_SCENE_SOURCES} ${GLINT_RENDER_SOURCES} ${GLINT_IMAGE_SOURCES} ${GLINT_GPU_SOURCES}
  ${GLINT_POVRAY_SOURCES} ${GLINT_STUDY_SOURCES} ${GLINT_REPORT_SOURCES} ${GLINT_CLI_LIB_SOURCES})
set_target_properties(glintlib PROPERTIES OUTPUT_NAME glint)
# src/ for the library's own (internal) headers, include/ for the public ones
# (include/glint/*.h, what an installed program sees).
target_include_directories(glintlib PUBLIC $<BUILD_INTERFACE:${GLINT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(Threads REQUIRED)
target_link_libraries(glintlib PUBLIC PkgConfig::YAML PkgConfig::JANSSON PkgConfig::PNG
  OpenEXR::OpenEXRCore OpenMP::OpenMP_C Threads::Threads ${CMAKE_DL_LIBS} ${MATH_LIBRARY})
target_compile_definitions(glintlib PUBLIC
  $<BUILD_INTERFACE:GLINT_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}">
  $<BUILD_INTERFACE:GLINT_VERSION="${PROJECT_VERSION}">)
glint_target_flags(glintlib)
if(GLINT_USE_LTO)
  target_compile_options(glintlib PRIVATE -ffat-lto-objects)
endif()

# The C++ bridges, loaded by image_loader.c when first needed. Each carries its own
# copy of the small util helpers and binds its symbols to itself (-Bsymbolic), so
# it never depends on what the loading program exports.
# libglint_image.so: OpenImageIO (reading, comparison, heat maps; the heat maps are
# PNGs, written by its own copy of the writers and the display transform).
add_library(glint_image SHARED ${GLINT_IMAGE_BRIDGE_SOURCES} ${GLINT_IMAGE_DISPLAY_SOURCES}
  ${GLINT_IMAGE_WRITER_SOURCES} ${GLINT_SOURCE_DIR}/util/error.c
  ${GLINT_SOURCE_DIR}/util/fileio.c ${GLINT_SOURCE_DIR}/util/image.c
  ${GLINT_SOURCE_DIR}/util/bigbuf.c)
target_link_libraries(glint_image PRIVATE PkgConfig::OIIO PkgConfig::OCIO PkgConfig::PNG
  OpenEXR::OpenEXRCore OpenMP::OpenMP_C ${MATH_LIBRARY})
# libglint_display.so: OpenColorIO only (the display transform of a PNG), so that
# writing a PNG never loads OpenImageIO.
add_library(glint_display SHARED ${GLINT_IMAGE_DISPLAY_SOURCES}
  ${GLINT_SOURCE_DIR}/util/error.c)
target_link_libraries(glint_display PRIVATE PkgConfig::OCIO)
include(GNUInstallDirs)
foreach(bridge glint_image glint_display)
  target_include_directories(${bridge} PRIVATE ${GLINT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_options(${bridge} PRIVATE -Wl,-Bsymbolic)
  target_compile_definitions(${bridge} PRIVATE GLINT_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}")
  glint_target_flags(${bridge})
  add_dependencies(glintlib ${bridge})
  # Where the library is looked for: the build tree's copy, then the installed one
  # (image_loader.c; $GLINT_IMAGE_LIB / $GLINT_DISPLAY_LIB override both, e.g. for
  # a moved install).
  string(TOUPPER ${bridge} macro)
  target_compile_definitions(glintlib PRIVATE ${macro}_LIB_PATH="$<TARGET_FILE:${bridge}>"
    ${macro}_LIB_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:${bridge}>")
  if(GLINT_SANITIZE AND GLINT_SANITIZE_LINK_BRIDGES)
    # linked at start-up (see the option): image_loader.c's dlopen then finds them loaded
    target_link_libraries(glintlib PUBLIC -Wl,--no-as-needed ${bridge} -Wl,--as-needed)
  endif()
endforeach()

add_executable(glint ${GLINT_CLI_MAIN_SOURCES})
target_link_libraries(glint PRIVATE glintlib)
glint_target_flags(glint)

# glint-mpi: render (and later cost and report) over MPI ranks (docs/cluster.md). A
# separate executable, so that glint itself never links or loads MPI (measured in
# docs/cluster.md). On by default where an MPI is found (Debian: libopenmpi-dev);
# without one the build goes on and the `mpi` tests say why they skip.
find_package(MPI COMPONENTS C QUIET)
option(GLINT_MPI "Build glint-mpi (needs MPI: libopenmpi-dev)" ${MPI_C_FOUND})
if(GLINT_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  add_executable(glint-mpi ${GLINT_CLI_MPI_SOURCES})
  target_link_libraries(glint-mpi PRIVATE glintlib MPI::MPI_C)
  glint_target_flags(glint-mpi)
  message(STATUS "glint: building glint-mpi with MPI ${MPI_C_VERSION}")
endif()

# ---- install: cmake --install BUILD [--prefix DIR] --------------------------------
# lib/libglint.a (static: every program gets the tested code, no ABI to keep),
# lib/libglint_image.so and lib/libglint_display.so (loaded at run time by the image
# functions), bin/glint,
# include/glint/*.h (the public headers, and only those), a pkg-config file and a
# CMake package: find_package(glint) gives glint::glint. Both are relocatable: they
# find the prefix from where they were installed. tests/install builds a consumer
# against an installed tree both ways.
set_target_properties(glintlib PROPERTIES EXPORT_NAME glint)
set_target_properties(glint_image PROPERTIES EXPORT_NAME image)
set_target_properties(glint_display PROPERTIES EXPORT_NAME display)
target_include_directories(glintlib INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(GLINT_SANITIZE)
  # a sanitized libglint.a needs the sanitizer runtimes in whatever links it
  target_link_options(glintlib INTERFACE -fsanitize=address,undefined)
  set(GLINT_PC_SANITIZE "-fsanitize=address,undefined")
endif()
if(GLINT_COVERAGE)
  # an instrumented libglint.a needs libgcov in whatever links it
  target_link_options(glintlib INTERFACE --coverage)
  set(GLINT_PC_SANITIZE "${GLINT_PC_SANITIZE} --coverage")
endif()
install(TARGETS glintlib glint_image glint_display EXPORT glintTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
set(GLINT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/glint)
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION ${GLINT_CMAKE_DIR})

# What libglint.a links, for the two package files. Keep in step with
# target_link_libraries(glintlib): pkg-config modules, then plain flags (OpenEXR's
# pkg-config module would add its C++ libraries: the C one is named alone, by the
# unversioned name its development package installs).
set(GLINT_PC_REQUIRES "yaml-0.1 jansson libpng")
set(GLINT_PC_LIBS "-lOpenEXRCore ${OpenMP_C_FLAGS} -pthread")
foreach(lib ${CMAKE_DL_LIBS})
  string(APPEND GLINT_PC_LIBS " -l${lib}")
endforeach()
string(APPEND GLINT_PC_LIBS " -lm ${GLINT_PC_SANITIZE}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/glint.pc @ONLY CONTENT [=[
prefix=${pcfiledir}/../..
libdir=${prefix}/@CMAKE_INSTALL_LIBDIR@
includedir=${prefix}/@CMAKE_INSTALL_INCLUDEDIR@

Name: glint
Description: Whitted ray tracer and optics test harness (optics, scene loading, rendering)
Version: @PROJECT_VERSION@
Requires: @GLINT_PC_REQUIRES@
Cflags: -I${includedir}
Libs: -L${libdir} -lglint @GLINT_PC_LIBS@
]=])
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glint.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/glintConfig.cmake @ONLY CONTENT [=[
# glint's CMake package: find_package(glint) gives the target glint::glint
# (libglint.a with the public headers of include/glint/).
include(CMakeFindDependencyMacro)
find_dependency(PkgConfig)
# the imported targets libglint.a's interface names, made as glint's build made them
if(NOT TARGET PkgConfig::YAML)
  pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
endif()
if(NOT TARGET PkgConfig::JANSSON)
  pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
endif()
if(NOT TARGET PkgConfig::PNG)
  pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
endif()
find_dependency(OpenEXR 3.1 CONFIG)
find_dependency(OpenMP COMPONENTS C)
find_dependency(Threads)
include("${CMAKE_CURRENT_LIST_DIR}/glintTargets.cmake")
]=])
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glintConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glintConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/glintConfigVersion.cmake DESTINATION ${GLINT_CMAKE_DIR})

enable_testing()
# glint_add_test(NAME name LABELS l1 [l2] SOURCES a.c [b.c] [LIBS ...] [ARGS ...])
# One ctest entry per test, with labels (libgit2's add_clar_test).
function(glint_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "LABELS;SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE glintlib PkgConfig::CMOCKA ${T_LIBS})
  glint_target_flags(${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}"
    ENVIRONMENT "GLINT_SOURCE_ROOT=${CMAKE_CURRENT_SOURCE_DIR};GLINT_EXE=$<TARGET_FILE:glint>")
  if(T_TIMEOUT)
    # A script's TIMEOUT guards against a hang; its checks of speed are its own
    # (badinput's QUICK_SECONDS per command). Under the sanitizers every run is slower
    # (and with GLINT_SANITIZE_LINK_BRIDGES each glint process links OpenImageIO's tree
    # at start-up, ~1 s of CPU): the guard grows by GLINT_SANITIZE_TIMEOUT_FACTOR.
    if(GLINT_SANITIZE)
      math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${GLINT_SANITIZE_TIMEOUT_FACTOR}")
    elseif(GLINT_COVERAGE)
      math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${GLINT_COVERAGE_TIMEOUT_FACTOR}")
    endif()
    set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()
set(GLINT_SANITIZE_TIMEOUT_FACTOR 3)
# The coverage build (-O0, counters on every line) runs the compute-heavy tests
# ~5x slower than Release (hardcases_nan_stress: 13 s against ~70 s): their
# guards grow by this factor there.
set(GLINT_COVERAGE_TIMEOUT_FACTOR 5)
# glint_add_script_test(NAME name LABELS l SCRIPT path [ARGS ...]): a bash test that
# drives the glint executable (CLI contract, exit codes, files on disk).
function(glint_add_script_test)
  cmake_parse_arguments(T "" "NAME;SCRIPT;TIMEOUT" "LABELS;ARGS" ${ARGN})
  add_test(NAME ${T_NAME} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${T_SCRIPT} ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}"
    ENVIRONMENT "GLINT_SOURCE_ROOT=${CMAKE_CURRENT_SOURCE_DIR};GLINT_EXE=$<TARGET_FILE:glint>;GLINT_BUILD_DIR=${CMAKE_BINARY_DIR}")
  if(T_TIMEOUT)
    # A script's TIMEOUT guards against a hang; its checks of speed are its own
    # (badinput's QUICK_SECONDS per command). Under the sanitizers every run is slower
    # (and with GLINT_SANITIZE_LINK_BRIDGES each glint process links OpenImageIO's tree
    # at start-up, ~1 s of CPU): the guard grows by GLINT_SANITIZE_TIMEOUT_FACTOR.
    if(GLINT_SANITIZE)
      math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${GLINT_SANITIZE_TIMEOUT_FACTOR}")
    elseif(GLINT_COVERAGE)
      math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${GLINT_COVERAGE_TIMEOUT_FACTOR}")
    endif()
    set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()
set(GLINT_SANITIZE_TIMEOUT_FACTOR 3)

if(GLINT_BUILD_TESTS)
  include(tests/tests.cmake)
  include(validation/validation.cmake)
endif()
include(bench/bench.cmake)
