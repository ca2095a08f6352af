# kernels/: the OpenCL C kernels and the host runtime that builds and runs them. The kernels
# include the shared cores (isa_model/core/, traversal/core/), which their libraries list in
# the BVHSIM_KERNEL_HEADERS property; all are embedded into the binary at build time.
get_target_property(isa_core_headers bvhsim_isa_core BVHSIM_KERNEL_HEADERS)
get_target_property(traversal_core_headers bvhsim_traversal_core BVHSIM_KERNEL_HEADERS)
file(GLOB BVHSIM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cl
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_sources.cpp)
list(JOIN isa_core_headers "|" isa_core_list)
list(JOIN traversal_core_headers "|" traversal_core_list)
list(JOIN BVHSIM_KERNEL_SOURCES "|" kernel_list)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DFILES=${isa_core_list}|${traversal_core_list}|${kernel_list}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_sources.cmake
  DEPENDS ${isa_core_headers} ${traversal_core_headers} ${BVHSIM_KERNEL_SOURCES}
          ${PROJECT_SOURCE_DIR}/cmake/embed_sources.cmake
  COMMENT "Embedding the OpenCL kernels and the shared cores"
  VERBATIM)

add_library(bvhsim_opencl STATIC src/opencl_runtime.cpp ${embedded})
target_include_directories(bvhsim_opencl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bvhsim_opencl PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(bvhsim_opencl PUBLIC OpenCL::OpenCL bvhsim_isa_core bvhsim_traversal_core)
