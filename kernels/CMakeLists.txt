# OpenCL C kernels and the host runtime that builds and runs them. The kernels include the
# shared cores (isa_model/core/, traversal/core/); all are embedded into the binary at build time.
file(GLOB BVHSIM_CORE_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/isa_model/core/*.h
     ${PROJECT_SOURCE_DIR}/traversal/core/*.h)
file(GLOB BVHSIM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cl
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_sources.cpp)
list(JOIN BVHSIM_CORE_HEADERS "|" core_list)
list(JOIN BVHSIM_KERNEL_SOURCES "|" kernel_list)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DFILES=${core_list}|${kernel_list}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_sources.cmake
  DEPENDS ${BVHSIM_CORE_HEADERS} ${BVHSIM_KERNEL_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/embed_sources.cmake
  COMMENT "Embedding the OpenCL kernels and the shared core"
  VERBATIM)

add_library(bvhsim_opencl STATIC host/opencl_runtime.cpp ${embedded})
target_include_directories(bvhsim_opencl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bvhsim_opencl PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(bvhsim_opencl PUBLIC OpenCL::OpenCL bvhsim_isa_core)
