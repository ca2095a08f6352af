bvhsim_add_test(study_test
  SOURCES sweep_grid_test.cpp sweep_table_test.cpp sweep_plan_test.cpp
  LIBS bvhsim_study bvhsim_render bvhsim_scene)
