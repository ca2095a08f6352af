# Tests of bvh/: the builder, the encoder, the validator and Embree's reference build.
bvhsim_add_test(bvh_test
  SOURCES builder_test.cpp coverage_table_test.cpp encoder_test.cpp validator_test.cpp embree_reference_test.cpp
          node_formats_test.cpp box16_encoding_test.cpp pair_and_collapse_test.cpp
  LIBS bvhsim_scene bvhsim_bvh)
# The 10 M triangle city: generation, build, validation and determinism (a few seconds).
bvhsim_add_test(bvh_large_scene_test SOURCES large_scene_test.cpp LIBS bvhsim_scene bvhsim_bvh LABELS large)
bvhsim_add_test(bvh_sah_pin_test SOURCES sah_pin_test.cpp LIBS bvhsim_scene bvhsim_bvh)
# The builder's per-node split (bvh/src/sah_binning.h): its two small-node forms, and each x86-64
# clone against the portable build.
bvhsim_add_test(bvh_sah_binning_test SOURCES sah_binning_test.cpp sah_binning_avx2_test.cpp sah_binning_avx512_test.cpp
  LIBS bvhsim_bvh)
target_include_directories(bvh_sah_binning_test PRIVATE ${PROJECT_SOURCE_DIR}/bvh/src)
