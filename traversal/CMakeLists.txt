# traversal/: Listing 1 written once (core/, shared with the OpenCL kernels), the two backends
# behind one interface, the LOD policy (ray cones, material sampling at proxies), the ray
# batches that drive traversal, and Embree 3 on the same rays (docs/traversal.md).

# The backends: cpu always, opencl when built with it.
add_library(bvhsim_traversal STATIC src/traversal_backend.cpp src/cpu_backend.cpp)
target_include_directories(bvhsim_traversal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_traversal PUBLIC bvhsim_traversal_core bvhsim_isa bvhsim_host Threads::Threads)
if(BVHSIM_WITH_OPENCL)
  target_sources(bvhsim_traversal PRIVATE src/opencl_backend.cpp)
  target_compile_definitions(bvhsim_traversal PUBLIC BVHSIM_WITH_OPENCL)
  target_link_libraries(bvhsim_traversal PUBLIC bvhsim_opencl)
endif()

# The LOD policy, material sampling at proxies, and the ray batches that drive traversal.
add_library(bvhsim_lod STATIC src/ray_cone.cpp src/material_sampling.cpp src/ray_batches.cpp
            src/density_tiles.cpp)
target_include_directories(bvhsim_lod PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_lod PUBLIC bvhsim_bvh bvhsim_traversal_core glm::glm)

# Embree 3 on the same triangles: the exact-hit oracle and the speed anchor.
add_library(bvhsim_embree_tracer STATIC src/embree_tracer.cpp)
target_include_directories(bvhsim_embree_tracer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_embree_tracer PUBLIC bvhsim_scene bvhsim_traversal_core PRIVATE embree)

# Workloads: camera and AO ray batches on a prepared scene, traced on a backend; traced
# batches as the timing model's streams.
add_library(bvhsim_workloads STATIC src/ray_workload.cpp src/timing_streams.cpp src/piecewise_trace.cpp
            src/workload_timing.cpp)
target_include_directories(bvhsim_workloads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_workloads PUBLIC bvhsim_traversal bvhsim_lod bvhsim_bvh bvhsim_timing
                      nlohmann_json::nlohmann_json)

# The cpu backend's traversal loop inlines the box32 vector path (isa_model/core/bvh_vector4.h)
# into its own AVX2 and portable clones, rather than calling the path's clones once per node.
set_source_files_properties(src/cpu_backend.cpp PROPERTIES COMPILE_DEFINITIONS BVH_INLINE_VECTOR_PATH)
