# The LCAC overland federation.  See README.md for the two commands a new
# user types; this file only wires the libraries and programs together.
cmake_minimum_required(VERSION 3.25)
project(lcac VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(LCAC_WERROR "Treat warnings as errors" OFF)
option(LCAC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# -ffp-contract=off: no fused multiply-add behind our back, so gcc and clang
# builds compute the same doubles and the reference runs stay comparable.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(LCAC_WERROR)
  add_compile_options(-Werror)
endif()
if(LCAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CycloneDDS REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode kinsol nvecserial sunlinsoldense sunmatrixdense)
find_package(GDAL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

set(LCAC_DEPLOY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/deploy)
# lib/, not Debian's lib/<multiarch>/, under any prefix: the CMake package
# and the pkg-config file find the prefix two folders up from themselves.
set(CMAKE_INSTALL_LIBDIR lib)
include(GNUInstallDirs)

enable_testing()
add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(federates)
add_subdirectory(tests)
include(cmake/install.cmake)
