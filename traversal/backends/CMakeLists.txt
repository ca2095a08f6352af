# Listing 1 (traversal/core/bvh_traverse.h) on the cpu and opencl backends.
add_library(bvhsim_traversal_core INTERFACE)
target_include_directories(bvhsim_traversal_core INTERFACE ${PROJECT_SOURCE_DIR}/traversal/core)
target_link_libraries(bvhsim_traversal_core INTERFACE bvhsim_isa_core)

add_library(bvhsim_traversal STATIC traversal_backend.cpp cpu_backend.cpp)
target_include_directories(bvhsim_traversal PUBLIC ${PROJECT_SOURCE_DIR}/traversal)
target_link_libraries(bvhsim_traversal PUBLIC bvhsim_traversal_core bvhsim_isa Threads::Threads)
if(BVHSIM_WITH_OPENCL)
  target_sources(bvhsim_traversal PRIVATE opencl_backend.cpp)
  target_compile_definitions(bvhsim_traversal PUBLIC BVHSIM_WITH_OPENCL)
  target_link_libraries(bvhsim_traversal PUBLIC bvhsim_opencl)
endif()

# The LOD policy, material sampling at proxies, and the ray batches that drive traversal.
add_library(bvhsim_lod STATIC ../lod/ray_cone.cpp ../lod/material_sampling.cpp ../rays/ray_batches.cpp)
target_include_directories(bvhsim_lod PUBLIC ${PROJECT_SOURCE_DIR}/traversal)
target_link_libraries(bvhsim_lod PUBLIC bvhsim_bvh bvhsim_traversal_core glm::glm)

# Embree 3 on the same triangles: the exact-hit oracle and the speed anchor.
add_library(bvhsim_embree_tracer STATIC ../reference/embree_tracer.cpp)
target_include_directories(bvhsim_embree_tracer PUBLIC ${PROJECT_SOURCE_DIR}/traversal)
target_link_libraries(bvhsim_embree_tracer PUBLIC bvhsim_scene bvhsim_traversal_core PRIVATE embree)
