bvhsim_add_test(render_test
  SOURCES metrics_test.cpp bsdf_test.cpp renderer_test.cpp image_test.cpp reference_test.cpp
          punctual_lights_test.cpp environment_test.cpp render_timing_test.cpp
          comparison_plan_test.cpp ray_stats_test.cpp render_fields_test.cpp
          comparison_errors_test.cpp
  LIBS bvhsim_render bvhsim_traversal bvhsim_lod bvhsim_bvh bvhsim_scene)
bvhsim_add_test(render_srgb_test SOURCES srgb_test.cpp LIBS bvhsim_render)
bvhsim_add_test(render_relmse_test SOURCES relmse_test.cpp LIBS bvhsim_render)
