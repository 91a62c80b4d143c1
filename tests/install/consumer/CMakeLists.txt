# A project outside the LCAC tree that builds against an installed one
# with find_package(lcac): what an integrator's own program does.
cmake_minimum_required(VERSION 3.25)
project(lcac_consumer LANGUAGES C)
find_package(lcac 0.1 REQUIRED)
add_executable(hover_check hover_check.c)
target_link_libraries(hover_check PRIVATE lcac::config)
target_compile_definitions(hover_check PRIVATE LCAC_INSTALLED_DATA_DIR="${lcac_DATA_DIR}")
