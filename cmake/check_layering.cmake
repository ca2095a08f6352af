# Script mode of the include check: cmake -DBVHSIM_SOURCE_DIR=<tree> [-DSTAMP=<file>] -P
# cmake/check_layering.cmake. Writes STAMP when the tree passes (the build's `layering` step).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/layering.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/layers.cmake)
bvhsim_check_includes(${BVHSIM_SOURCE_DIR})
if(STAMP)
  file(TOUCH ${STAMP})
endif()
