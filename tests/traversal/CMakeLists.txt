# Tests of traversal/: the backends agree bit for bit and with Embree, the traversal order,
# the LOD policy and ray cones.
bvhsim_add_test(traversal_backends_test
  SOURCES traversal_fixture.cpp backends_agree_test.cpp coverage_traversal_test.cpp lod_traversal_test.cpp observed_traversal_test.cpp reference_traversal_test.cpp embree_agreement_test.cpp
          node_formats_test.cpp
  LIBS bvhsim_traversal bvhsim_lod bvhsim_embree_tracer bvhsim_bvh bvhsim_scene bvhsim_timing)
bvhsim_add_test(traversal_order_test SOURCES traversal_order_test.cpp LIBS bvhsim_traversal)
bvhsim_add_test(traversal_lod_test SOURCES lod_policy_test.cpp LIBS bvhsim_lod)
bvhsim_add_test(traversal_accept_policy_test SOURCES lod_accept_policy_test.cpp LIBS bvhsim_lod)
bvhsim_add_test(traversal_ray_cone_width_test SOURCES ray_cone_width_test.cpp LIBS bvhsim_lod)
bvhsim_add_test(traversal_ray_batches_test SOURCES ray_batches_test.cpp LIBS bvhsim_lod)
bvhsim_add_test(traversal_workload_timing_test SOURCES workload_timing_test.cpp LIBS bvhsim_workloads)
bvhsim_add_test(traversal_density_timing_test SOURCES density_timing_test.cpp LIBS bvhsim_workloads)
