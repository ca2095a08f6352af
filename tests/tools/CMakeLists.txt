bvhsim_add_test(tools_isa_command_test SOURCES isa_command_test.cpp LIBS bvhsim_cli LABELS e2e)
add_dependencies(tools_isa_command_test bvhsim)
target_compile_definitions(tools_isa_command_test PRIVATE BVHSIM_EXE="$<TARGET_FILE:bvhsim>")
