# bvh/: the binned SAH builder, the encoder to the node memory image, the validator, the
# statistics, and Embree 3's builder as the reference (docs/architecture.md §2).
add_library(bvhsim_bvh STATIC
  src/binned_sah_builder.cpp
  src/node_image_encoder.cpp
  src/node_writers.cpp
  src/pair_nodes.cpp
  src/paired_build.cpp
  src/wide_collapse.cpp
  src/node_format.cpp
  src/box16_encoding.cpp
  src/build_bvh.cpp
  src/coverage_table.cpp
  src/bvh_validator.cpp
  src/bvh_statistics.cpp
  src/embree_reference.cpp
  src/prepared_scene.cpp)
target_include_directories(bvhsim_bvh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_bvh PUBLIC bvhsim_scene bvhsim_isa_core bvhsim_host Threads::Threads PRIVATE embree)
