# traversal/: scenes, the BVH and (later) the traversal and renderers (docs/architecture.md §2).
# Packages are found at the top level (CMakeLists.txt) so that their imported targets are
# visible to every consumer of these static libraries.

# The scene model, the glTF loader and the built-in procedural scenes.
add_library(bvhsim_scene STATIC
  scene/fingerprint.cpp
  scene/scene.cpp
  scene/texture.cpp
  scene/gltf_accessor.cpp
  scene/gltf_image_loader.cpp
  scene/gltf_nodes.cpp
  scene/gltf_primitives.cpp
  scene/gltf_materials.cpp
  scene/gltf_loader.cpp
  scene/gltf_schema.cpp
  scene/mesh_builder.cpp
  scene/procedural_textures.cpp
  scene/builtin_common.cpp
  scene/builtin_loft.cpp
  scene/builtin_courtyard.cpp
  scene/builtin_foliage.cpp
  scene/builtin_city.cpp
  scene/builtin_test_scenes.cpp
  scene/builtin_scenes.cpp
  scene/scene_source.cpp)
target_include_directories(bvhsim_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhsim_scene
  PUBLIC glm::glm
  PRIVATE TinyGLTF::TinyGLTF PkgConfig::OpenImageIO nlohmann_json::nlohmann_json)

# The BVH: binned SAH builder, encoder to the node memory image, validator, statistics,
# and Embree 3 as the reference.
add_library(bvhsim_bvh STATIC
  bvh/binned_sah_builder.cpp
  bvh/node_image_encoder.cpp
  bvh/build_bvh.cpp
  bvh/bvh_validator.cpp
  bvh/bvh_statistics.cpp
  bvh/embree_reference.cpp)
target_include_directories(bvhsim_bvh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhsim_bvh PUBLIC bvhsim_scene bvhsim_isa_core Threads::Threads PRIVATE embree)
add_subdirectory(backends)
add_subdirectory(render)
add_subdirectory(visits)
