# Tests of stats/: the schema registry and the output writer.
bvhsim_add_test(stats_schema_test SOURCES schema_test.cpp LIBS bvhsim_stats)
# The output writer: whole or absent, failed writes, SIGTERM cleanup (each fault in a child).
bvhsim_add_test(stats_output_file_test SOURCES output_file_test.cpp LIBS bvhsim_stats)
