bvhsim_add_test(isa_model_test
  SOURCES box_test_test.cpp box_lanes_test.cpp box_lanes_portable_test.cpp box_lanes_avx2_test.cpp box_lanes_avx512_test.cpp triangle_test_test.cpp lod_test.cpp lod_policy_reference_test.cpp operands_test.cpp tuned_forms_test.cpp vector_corpus.cpp
          corpus_test.cpp
  LIBS bvhsim_isa)
bvhsim_add_test(isa_dist29_exhaustive_test SOURCES dist29_test.cpp LIBS bvhsim_isa LABELS exhaustive)
add_subdirectory(timing)
bvhsim_add_test(isa_one_sided_cases_test SOURCES one_sided_cases_test.cpp LIBS bvhsim_isa)
