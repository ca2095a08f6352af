# Tests of visits/: the re-walk, the collector and the report.
bvhsim_add_test(visits_test SOURCES visit_walk_test.cpp why_line_test.cpp LIBS bvhsim_visits)
