bvhsim_add_test(timing_model_test
  SOURCES timing_closed_form_test.cpp timing_gate_test.cpp timing_property_test.cpp
          timing_config_test.cpp timing_report_test.cpp timing_frame_test.cpp
          timing_warm_test.cpp zeroed_host_buffer_test.cpp
  LIBS bvhsim_timing)
# The lookups' constant-geometry form against the general one (the library's private inline
# lookups, isa_model/timing/src/cache_access.h).
bvhsim_add_test(timing_cache_geometry_test SOURCES cache_geometry_test.cpp LIBS bvhsim_timing)
target_include_directories(timing_cache_geometry_test PRIVATE ${PROJECT_SOURCE_DIR}/isa_model/timing/src)
bvhsim_add_test(timing_port_rounding_test SOURCES timing_port_rounding_test.cpp LIBS bvhsim_timing)
