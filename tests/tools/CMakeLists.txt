bvhsim_add_test(tools_isa_command_test SOURCES isa_command_test.cpp LIBS bvhsim_cli LABELS e2e)
add_dependencies(tools_isa_command_test bvhsim)
target_compile_definitions(tools_isa_command_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")
bvhsim_add_test(tools_render_command_test SOURCES render_command_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)
add_dependencies(tools_render_command_test bvhsim)
target_compile_definitions(tools_render_command_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")

bvhsim_add_test(tools_bad_input_test SOURCES bad_input_test.cpp LIBS bvhsim_cli LABELS e2e)
add_dependencies(tools_bad_input_test bvhsim)
target_compile_definitions(tools_bad_input_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")

bvhsim_add_test(tools_trace_command_test SOURCES trace_command_test.cpp LIBS nlohmann_json::nlohmann_json LABELS e2e)
add_dependencies(tools_trace_command_test bvhsim)
target_compile_definitions(tools_trace_command_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")

bvhsim_add_test(tools_visits_command_test SOURCES visits_command_test.cpp LIBS nlohmann_json::nlohmann_json LABELS e2e)
add_dependencies(tools_visits_command_test bvhsim)
target_compile_definitions(tools_visits_command_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")
# The study's table reading (scripts/study_tables.py): break-even on synthetic curves.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME tools_study_tables_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_tables_test.py)
  set_tests_properties(tools_study_tables_test PROPERTIES LABELS unit TIMEOUT 60
                       ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
  # scripts/cluster_sweep.py on a local Dask scheduler and two workers (it starts and stops
  # them): the grid against the single-process sweep, reruns, a killed worker, a bad scene.
  add_test(NAME tools_cluster_sweep_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cluster_sweep_test.py
                   $<TARGET_FILE:bvhsim> ${PROJECT_BINARY_DIR}/test_tmp/cluster_sweep)
  set_tests_properties(tools_cluster_sweep_test PROPERTIES LABELS e2e TIMEOUT 600)
endif()

bvhsim_add_test(tools_schema_command_test SOURCES schema_command_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)
add_dependencies(tools_schema_command_test bvhsim)
target_compile_definitions(tools_schema_command_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")

bvhsim_add_test(tools_sweep_cells_test SOURCES sweep_cells_test.cpp LIBS nlohmann_json::nlohmann_json LABELS e2e)
add_dependencies(tools_sweep_cells_test bvhsim)
target_compile_definitions(tools_sweep_cells_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")

# The cell keys against the sweep's registry of settings, in process (no scene is built).
bvhsim_add_test(tools_sweep_settings_test SOURCES sweep_settings_test.cpp LIBS bvhsim_cli LABELS unit)

# Fault injection: the writing commands under a file-size limit, with stdout on /dev/full and
# with SIGTERM at random moments, each ending whole or with a clean error.
if(Python3_Interpreter_FOUND)
  add_test(NAME tools_fault_injection_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection_test.py)
  set_tests_properties(tools_fault_injection_test PROPERTIES LABELS e2e TIMEOUT 300
    ENVIRONMENT "BVHSIM_EXE=$<TARGET_FILE:bvhsim>;BVHSIM_TEST_TMP=${PROJECT_BINARY_DIR}/test_tmp/fault_injection;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endif()
