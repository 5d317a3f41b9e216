# A program outside glint's tree, built against an installed glint with
# find_package(glint): what tests/install/install_consumer.sh checks.
cmake_minimum_required(VERSION 3.20)
project(glint_consumer LANGUAGES C)
set(CMAKE_C_STANDARD 11)
find_package(glint 0.1 REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE glint::glint)
