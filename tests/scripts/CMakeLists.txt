# The Python scripts' tests (scripts/*.py): unittest suites run by the interpreter, matplotlib
# on its non-interactive Agg backend, scratch folders under <build>/test_tmp/scripts, and no
# __pycache__ written into the source tree.
# bvhsim_add_python_test(NAME TIMEOUT SECONDS LABELS ... [ENVIRONMENT VAR=VALUE ...]) registers
# NAME.py as the CTest test scripts_NAME.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/scripts: no Python 3 interpreter; the script tests are not registered")
  return()
endif()

function(bvhsim_add_python_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;ENVIRONMENT" ${ARGN})
  add_test(NAME scripts_${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  set_tests_properties(scripts_${name} PROPERTIES
    LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;BVHSIM_TEST_TMP=${PROJECT_BINARY_DIR}/test_tmp/scripts;${ARG_ENVIRONMENT}")
endfunction()

bvhsim_add_python_test(atomic_output_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(flip_mean_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(bench_summary_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(make_report_test TIMEOUT 120 LABELS unit)
bvhsim_add_python_test(study_report_test TIMEOUT 300 LABELS unit)
bvhsim_add_python_test(study_tables_rows_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(plot_study_test TIMEOUT 180 LABELS unit)
bvhsim_add_python_test(study_pareto_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(study_formats_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(study_bounces_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(command_line_test TIMEOUT 300 LABELS unit)
bvhsim_add_python_test(style_test TIMEOUT 60 LABELS unit)
# With the built bvhsim: it answers for the golden traces.
bvhsim_add_python_test(make_golden_expectations_test TIMEOUT 120 LABELS e2e
                       ENVIRONMENT BVHSIM_EXE=$<TARGET_FILE:bvhsim>)
bvhsim_add_python_test(schema_check_test TIMEOUT 120 LABELS e2e
                       ENVIRONMENT BVHSIM_EXE=$<TARGET_FILE:bvhsim>)
bvhsim_add_python_test(bench_summary_readme_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(mutants_list_test TIMEOUT 60 LABELS unit)
bvhsim_add_python_test(check_docs_test TIMEOUT 60 LABELS unit)
# The study's table reading (scripts/study_tables.py): break-even on synthetic curves.
bvhsim_add_python_test(study_tables_test TIMEOUT 60 LABELS unit)
# scripts/cluster_sweep.py on a local Dask scheduler and two workers (it starts and stops
# them): the grid against the single-process sweep, reruns, a killed worker, a bad scene.
add_test(NAME scripts_cluster_sweep_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cluster_sweep_test.py
                 $<TARGET_FILE:bvhsim> ${PROJECT_BINARY_DIR}/test_tmp/cluster_sweep)
set_tests_properties(scripts_cluster_sweep_test PROPERTIES LABELS e2e TIMEOUT 600
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
