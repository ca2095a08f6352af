# Tests of stats/: the schema registry.
bvhsim_add_test(stats_schema_test SOURCES schema_test.cpp LIBS bvhsim_stats)
