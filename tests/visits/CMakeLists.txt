# Tests of visits/: the ray observation, the collector and the report.
bvhsim_add_test(visits_test SOURCES ray_observation_test.cpp why_line_test.cpp LIBS bvhsim_visits)
