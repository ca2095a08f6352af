# traversal/core/: Listing 1 written once (docs/traversal.md §1): a header set in the common subset of C99 and OpenCL C 1.2. It is a layer
# of its own, below kernels/, which embeds it (docs/architecture.md §2).
add_library(bvhsim_traversal_core INTERFACE)
target_include_directories(bvhsim_traversal_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhsim_traversal_core INTERFACE bvhsim_isa_core)
file(GLOB traversal_core_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set_target_properties(bvhsim_traversal_core PROPERTIES BVHSIM_KERNEL_HEADERS "${traversal_core_headers}")
