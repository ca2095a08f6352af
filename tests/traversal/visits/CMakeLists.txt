# Tests of traversal/visits/: the re-walk, the collector and the report.
bvhsim_add_test(test_traversal_visits SOURCES test_visit_walk.cpp test_why_line.cpp LIBS bvhsim_visits)
