# The instruction model: the shared core (header-only, C99 / OpenCL C 1.2) and its C++ API.
add_library(bvhsim_isa_core INTERFACE)
target_include_directories(bvhsim_isa_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/core)
file(GLOB isa_core_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.h)
set_target_properties(bvhsim_isa_core PROPERTIES BVHSIM_KERNEL_HEADERS "${isa_core_headers}")

add_library(bvhsim_isa STATIC
  src/half.cpp
  src/operands.cpp
  src/insns/image_bvh_intersect_ray.cpp
  src/insns/image_bvh64_intersect_ray.cpp
  src/insns/image_bvh_intersect_ray_lod.cpp)
target_include_directories(bvhsim_isa PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_isa PUBLIC bvhsim_isa_core)
add_subdirectory(timing)
