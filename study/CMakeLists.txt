# study/: the study's grid: a sweep's cells with their content keys, running them in one process
# (sharing scenes, references and exact renders between cells) and the table assembled from the
# cells' records (docs/cli.md §2, §4).
add_library(bvhsim_study STATIC src/sweep_grid.cpp src/sweep_runner.cpp src/sweep_table.cpp
            src/sweep_schema.cpp src/sweep_column_readers.cpp src/sweep_columns_render.cpp
            src/sweep_columns_study.cpp)
target_include_directories(bvhsim_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_study PUBLIC bvhsim_render bvhsim_stats bvhsim_scene bvhsim_timing nlohmann_json::nlohmann_json)
