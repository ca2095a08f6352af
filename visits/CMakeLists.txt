# visits/: node-visit statistics: observes recorded or live traversals on the node image (the
# shared loop with its events on) and reports where the fetches go and where the LOD extension saves them.
add_library(bvhsim_visits STATIC src/ray_observation.cpp src/run_visits.cpp src/distribution.cpp src/visit_report.cpp
            src/why_line.cpp src/visit_runs.cpp src/visits_schema.cpp)
target_include_directories(bvhsim_visits PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_visits PUBLIC bvhsim_traversal_core bvhsim_traversal bvhsim_workloads bvhsim_render bvhsim_traces
                      nlohmann_json::nlohmann_json)
