bvhsim_add_test(kernels_isa_opencl_test
  SOURCES isa_eval_opencl_test.cpp ${PROJECT_SOURCE_DIR}/tests/isa_model/vector_corpus.cpp
  LIBS bvhsim_isa bvhsim_opencl LABELS opencl)
