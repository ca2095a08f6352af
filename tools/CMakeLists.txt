# The bvhsim executable: one file per subcommand, dispatched from main.cpp.

# The `bvhsim isa` line format alone (also the fuzz target's whole dependency).
add_library(bvhsim_isa_json STATIC bvhsim/isa_vector_json.cpp)
target_include_directories(bvhsim_isa_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhsim_isa_json PUBLIC bvhsim_isa nlohmann_json::nlohmann_json)

add_library(bvhsim_cli STATIC
  bvhsim/cli_args.cpp
  bvhsim/cmd_isa.cpp
  bvhsim/cmd_scenes.cpp
  bvhsim/cmd_bvh.cpp
  bvhsim/scene_setup.cpp
  bvhsim/view_options.cpp
  bvhsim/bvh_format_options.cpp
  bvhsim/cmd_traverse.cpp
  bvhsim/ray_workloads.cpp
  bvhsim/cmd_trace.cpp
  bvhsim/progress_bar.cpp
  bvhsim/ray_options.cpp
  bvhsim/render_options.cpp
  bvhsim/render_session.cpp
  bvhsim/render_summary.cpp
  bvhsim/reference_options.cpp
  bvhsim/cmd_render.cpp
  bvhsim/cmd_sweep.cpp
  bvhsim/sweep_options.cpp
  bvhsim/timing_setup.cpp
  bvhsim/cmd_timing.cpp
  bvhsim/visits_runs.cpp
  bvhsim/cmd_visits.cpp
  bvhsim/output_schema.cpp
  bvhsim/cmd_schema.cpp)
target_include_directories(bvhsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhsim_cli PUBLIC bvhsim_isa_json bvhsim_isa bvhsim_scene bvhsim_bvh bvhsim_traversal bvhsim_lod
                      bvhsim_embree_tracer bvhsim_workloads bvhsim_traces bvhsim_render bvhsim_timing bvhsim_visits bvhsim_study nlohmann_json::nlohmann_json)
# cmd_visits.cpp runs scripts/plot_visits.py from the source tree.

add_executable(bvhsim bvhsim/main.cpp)
target_link_libraries(bvhsim PRIVATE bvhsim_cli)
