# stats/: the output files' schema: every field of stats.json, the timing report and the sweep
# table registered once with its unit and doc string (docs/conventions.md §4); and how every
# output file is written: whole or not at all, each write checked (docs/conventions.md §5).
add_library(bvhsim_stats STATIC src/schema.cpp src/output_file.cpp)
target_include_directories(bvhsim_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_stats PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
