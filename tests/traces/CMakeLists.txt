bvhsim_add_test(traces_test SOURCES trace_test.cpp LIBS bvhsim_traces bvhsim_lod bvhsim_scene bvhsim_bvh)
