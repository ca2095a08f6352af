# Node-visit statistics: re-walks recorded or live traversals against the node image and
# reports where the fetches go and where the LOD extension saves them.
add_library(bvhsim_visits STATIC visit_walk.cpp run_visits.cpp distribution.cpp visit_report.cpp
            why_line.cpp)
target_include_directories(bvhsim_visits PUBLIC ${PROJECT_SOURCE_DIR}/traversal)
target_link_libraries(bvhsim_visits PUBLIC bvhsim_traversal_core bvhsim_traversal nlohmann_json::nlohmann_json)
