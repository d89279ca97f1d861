cmake_minimum_required(VERSION 3.25)
project(colibri VERSION 0.1.0 LANGUAGES C CXX)  # C: FindMPI C and SUNDIALS' OpenMP dependency

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(COLIBRI_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(COLIBRI_FUZZ "Build the libFuzzer targets in fuzz/ (clang; ASan and UBSan)" OFF)
option(COLIBRI_WERROR "Treat warnings as errors" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# The six chosen numerical libraries (../shared/deps.md), plus yaml-cpp and nlohmann_json.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS ida kinsol nvecserial sunmatrixdense sunlinsoldense sunmatrixsparse sunlinsolklu)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSc REQUIRED IMPORTED_TARGET PETSc>=3.18)
pkg_check_modules(SLEPc REQUIRED IMPORTED_TARGET SLEPc>=3.18)
find_package(GSL 2.7 REQUIRED)
set(HDF5_PREFER_PARALLEL OFF)  # serial HDF5 only (deps.md, pitfalls 1-3)
find_package(HDF5 1.10 REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
# KLU (SuiteSparse), the sparse LU that SUNDIALS' sunlinsolklu also uses.
find_library(KLU_LIBRARY klu REQUIRED)
find_path(KLU_INCLUDE_DIR suitesparse/klu.h REQUIRED)

set(COLIBRI_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(COLIBRI_WERROR)
  list(APPEND COLIBRI_WARNINGS -Werror)
endif()
if(COLIBRI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(COLIBRI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "COLIBRI_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
  endif()
  # Coverage for libFuzzer in every object; the fuzzer's main is linked into fuzz/ only.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

file(GLOB_RECURSE COLIBRI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER COLIBRI_SOURCES EXCLUDE REGEX "/src/app/")
add_library(colibri_core STATIC ${COLIBRI_SOURCES})
target_include_directories(colibri_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(colibri_core PRIVATE ${COLIBRI_WARNINGS})
target_link_libraries(colibri_core PUBLIC
  Eigen3::Eigen
  SUNDIALS::ida SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu
  PkgConfig::SLEPc PkgConfig::PETSc MPI::MPI_CXX
  GSL::gsl hdf5::hdf5_cpp hdf5::hdf5 yaml-cpp nlohmann_json::nlohmann_json ${KLU_LIBRARY})
target_compile_definitions(colibri_core PUBLIC COLIBRI_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  COLIBRI_VERSION="${PROJECT_VERSION}")

file(GLOB COLIBRI_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
add_executable(colibri ${COLIBRI_APP_SOURCES})
target_compile_options(colibri PRIVATE ${COLIBRI_WARNINGS})
target_link_libraries(colibri PRIVATE colibri_core)

option(COLIBRI_TESTS "Build the tests" ON)
if(COLIBRI_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(COLIBRI_FUZZ)
  add_subdirectory(fuzz)
endif()

option(COLIBRI_BENCH "Build the benchmarks" ON)
if(COLIBRI_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
