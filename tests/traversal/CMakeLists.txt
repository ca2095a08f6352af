# Tests of traversal/ (scenes and the BVH), mirroring the source tree.
bvhsim_add_test(test_traversal_scene
  SOURCES scene/test_builtin_scenes.cpp scene/test_gltf_loader.cpp scene/test_gltf_corrupted.cpp
          scene/test_texture.cpp scene/test_cameras.cpp scene/test_gltf_textures.cpp
          scene/gltf_test_files.cpp
  LIBS bvhsim_scene bvhsim_bvh PkgConfig::OpenImageIO)
bvhsim_add_test(test_traversal_bvh
  SOURCES bvh/test_builder.cpp bvh/test_encoder.cpp bvh/test_validator.cpp
          bvh/test_embree_reference.cpp
  LIBS bvhsim_scene bvhsim_bvh)
# The 10 M triangle city: generation, build, validation and determinism (a few seconds).
bvhsim_add_test(test_traversal_large
  SOURCES bvh/test_large_scene.cpp
  LIBS bvhsim_scene bvhsim_bvh
  LABELS large)
bvhsim_add_test(test_traversal_sah_pin SOURCES bvh/test_sah_pin.cpp LIBS bvhsim_scene bvhsim_bvh)
bvhsim_add_test(traversal_rays_test SOURCES rays/ray_batches_test.cpp LIBS bvhsim_lod)
