cmake_minimum_required(VERSION 3.25)
project(bvhsim LANGUAGES C CXX VERSION 0.1.0)

# Options, each with its default and what it is for.
option(BVHSIM_WITH_OPENCL "Build the OpenCL backend and its tests (PoCL or any OpenCL 1.2 device)" ON)
option(BVHSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BVHSIM_BUILD_BENCH "Build the Google Benchmark benchmarks" ON)
option(BVHSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BVHSIM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every fp32 operation written in the core is one IEEE operation on every backend: no FMA
# contraction, no fast-math (the cpu and opencl backends must agree bit for bit).
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
if(BVHSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BVHSIM_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BVHSIM_SANITIZE)
  # Sanitizer instrumentation makes GCC 12 report -Wmaybe-uninitialized inside libstdc++'s
  # std::regex and std::function: noise, not findings.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# Scenes and the BVH (scene/, bvh/): glTF through tinygltf, images through OpenImageIO, Embree 3 as
# the reference builder. Debian's OpenImageIOConfig.cmake references the openimageio-tools
# executables (/usr/bin/iconvert, ...), which the set-up does not install, so OpenImageIO is
# found through its pkg-config file instead.
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
# Its utility library alone (FarmHash for the fingerprints, scene/fingerprint.h): nine shared
# libraries, where the codecs bring about 260 (image_codecs/ loads those on first use).
find_library(OpenImageIO_Util_LIBRARY OpenImageIO_Util REQUIRED HINTS ${OpenImageIO_LIBRARY_DIRS})
add_library(bvhsim::OpenImageIO_Util INTERFACE IMPORTED)
target_include_directories(bvhsim::OpenImageIO_Util INTERFACE ${OpenImageIO_INCLUDE_DIRS})
target_link_libraries(bvhsim::OpenImageIO_Util INTERFACE ${OpenImageIO_Util_LIBRARY})
if(BVHSIM_WITH_OPENCL)
  find_package(OpenCL REQUIRED)
endif()

if(BVHSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The components, in the order of the data flow; each may use only those above it
# (cmake/layers.cmake, checked by cmake/layering.cmake at configure and at build time).
add_subdirectory(stats)
add_subdirectory(host)
add_subdirectory(isa_model)
add_subdirectory(traversal/core)
if(BVHSIM_WITH_OPENCL)
  add_subdirectory(kernels)
endif()
add_subdirectory(image_codecs)
add_subdirectory(scene)
add_subdirectory(bvh)
add_subdirectory(traversal)
add_subdirectory(render)
add_subdirectory(traces)
add_subdirectory(visits)
add_subdirectory(study)
add_subdirectory(tools)

if(BVHSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)

if(BVHSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Dependencies run one way: checked now (includes and links) and at every build (includes).
include(cmake/layering.cmake)
include(cmake/layers.cmake)
bvhsim_check_includes(${PROJECT_SOURCE_DIR})
bvhsim_check_links(${PROJECT_SOURCE_DIR})
file(GLOB_RECURSE layered_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/isa_model/*.h
     ${PROJECT_SOURCE_DIR}/isa_model/*.cpp ${PROJECT_SOURCE_DIR}/kernels/*.cl ${PROJECT_SOURCE_DIR}/kernels/*.h
     ${PROJECT_SOURCE_DIR}/kernels/*.cpp)
foreach(component stats scene bvh traversal visits render traces tools)
  file(GLOB_RECURSE component_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${component}/*.h
       ${PROJECT_SOURCE_DIR}/${component}/*.cpp)
  list(APPEND layered_sources ${component_sources})
endforeach()
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/layering.stamp
  COMMAND ${CMAKE_COMMAND} -DBVHSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DSTAMP=${PROJECT_BINARY_DIR}/layering.stamp
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
  DEPENDS ${layered_sources} ${PROJECT_SOURCE_DIR}/cmake/layers.cmake ${PROJECT_SOURCE_DIR}/cmake/layering.cmake
  COMMENT "Checking the layering of includes (cmake/layers.cmake)"
  VERBATIM)
add_custom_target(layering ALL DEPENDS ${PROJECT_BINARY_DIR}/layering.stamp)
