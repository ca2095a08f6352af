# The cycle-approximate timing model (isa_model/timing/README.md): an observer of the instruction
# streams; it never computes an instruction's result. The model in a page: README.md.
add_library(bvhsim_timing STATIC
  src/instruction_streams.cpp
  src/timing_config.cpp
  src/cache_hierarchy.cpp
  src/zeroed_host_buffer.cpp
  src/simulate.cpp
  src/wave_iteration.cpp
  src/frame_simulator.cpp
  src/functional_warming.cpp
  src/timing_report.cpp
  src/sensitivity.cpp
  src/timing_schema.cpp
  src/time_frame.cpp
  src/frame_comparison.cpp)
target_include_directories(bvhsim_timing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_timing PUBLIC bvhsim_isa_core bvhsim_stats nlohmann_json::nlohmann_json)
