# End-to-end tests of the bvhsim binary share one harness (cli_harness.h). bvhsim_add_cli_test
# builds a test that runs the binary (BVHSIM_EXE), after it is built.
function(bvhsim_add_cli_test name)
  bvhsim_add_test(${name} ${ARGN})
  add_dependencies(${name} bvhsim)
  target_compile_definitions(${name} PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")
endfunction()

bvhsim_add_cli_test(tools_isa_command_test SOURCES isa_command_test.cpp LIBS bvhsim_cli LABELS e2e)
bvhsim_add_cli_test(tools_render_command_test SOURCES render_command_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)

bvhsim_add_cli_test(tools_bad_input_test SOURCES bad_input_test.cpp LIBS bvhsim_cli LABELS e2e)

bvhsim_add_cli_test(tools_trace_command_test SOURCES trace_command_test.cpp LIBS nlohmann_json::nlohmann_json LABELS e2e)

bvhsim_add_cli_test(tools_lod_policy_command_test SOURCES lod_policy_command_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)

bvhsim_add_cli_test(tools_visits_command_test SOURCES visits_command_test.cpp LIBS nlohmann_json::nlohmann_json LABELS e2e)

bvhsim_add_cli_test(tools_coverage_command_test SOURCES coverage_command_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)

bvhsim_add_cli_test(tools_schema_command_test SOURCES schema_command_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)

bvhsim_add_cli_test(tools_timing_command_test SOURCES timing_command_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)

bvhsim_add_cli_test(tools_sweep_cells_test SOURCES sweep_cells_test.cpp LIBS nlohmann_json::nlohmann_json LABELS e2e)

# The cell keys against the sweep's registry of settings, in process (no scene is built).
bvhsim_add_test(tools_sweep_settings_test SOURCES sweep_settings_test.cpp LIBS bvhsim_cli LABELS unit)

# Fault injection: the writing commands under a file-size limit, with stdout on /dev/full and
# with SIGTERM at random moments, each ending whole or with a clean error (95 s on the Release
# build; the timeout leaves room for the sanitizer build, which runs it too).
if(Python3_Interpreter_FOUND)
  add_test(NAME tools_fault_injection_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection_test.py)
  set_tests_properties(tools_fault_injection_test PROPERTIES LABELS e2e TIMEOUT 900
    ENVIRONMENT "BVHSIM_EXE=$<TARGET_FILE:bvhsim>;BVHSIM_TEST_TMP=${PROJECT_BINARY_DIR}/test_tmp/fault_injection;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endif()

# glTF lighting end to end: the default sky, the black-image refusal, punctual lights.
bvhsim_add_cli_test(tools_lighting_command_test
                SOURCES lighting_command_test.cpp ../scene/gltf_test_files.cpp
                LIBS nlohmann_json::nlohmann_json LABELS e2e)
