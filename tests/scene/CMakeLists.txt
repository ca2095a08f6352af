# Tests of scene/: built-in scenes, cameras, textures and the glTF loader on valid and
# corrupted files.
bvhsim_add_test(scene_test
  SOURCES builtin_scenes_test.cpp gltf_loader_test.cpp gltf_corrupted_test.cpp texture_test.cpp
          cameras_test.cpp gltf_textures_test.cpp gltf_test_files.cpp view_request_test.cpp
          gltf_lights_test.cpp
  LIBS bvhsim_scene bvhsim_bvh PkgConfig::OpenImageIO)
