# scene/: the scene model, the glTF 2.0 loader and the built-in procedural scenes with their
# views (docs/architecture.md §2). Decodes glTF images through image_codecs/.
add_library(bvhsim_scene STATIC
  src/fingerprint.cpp
  src/scene.cpp
  src/texture.cpp
  src/gltf_accessor.cpp
  src/gltf_image_loader.cpp
  src/gltf_nodes.cpp
  src/gltf_primitives.cpp
  src/gltf_materials.cpp
  src/gltf_lights.cpp
  src/gltf_loader.cpp
  src/gltf_schema.cpp
  src/mesh_builder.cpp
  src/procedural_textures.cpp
  src/builtin_common.cpp
  src/builtin_loft.cpp
  src/builtin_courtyard.cpp
  src/builtin_foliage.cpp
  src/builtin_city.cpp
  src/builtin_test_scenes.cpp
  src/builtin_scenes.cpp
  src/scene_source.cpp
  src/view_request.cpp)
target_include_directories(bvhsim_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_scene
  PUBLIC glm::glm
  PRIVATE bvhsim_image_codecs TinyGLTF::TinyGLTF bvhsim::OpenImageIO_Util nlohmann_json::nlohmann_json)
