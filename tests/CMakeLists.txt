# GoogleTest suites, mirroring the source tree. bvhsim_add_test(NAME SOURCES ... LIBS ...
# [LABELS ...]) builds one test binary and registers its tests with CTest.
function(bvhsim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    BVHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BVHSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(stats)
add_subdirectory(host)
add_subdirectory(isa_model)
if(BVHSIM_WITH_OPENCL)
  add_subdirectory(kernels)
endif()
add_subdirectory(image_codecs)
add_subdirectory(scene)
add_subdirectory(bvh)
add_subdirectory(traversal)
add_subdirectory(visits)
add_subdirectory(render)
add_subdirectory(study)
add_subdirectory(traces)
add_subdirectory(tools)
add_subdirectory(scripts)

# The layering check itself (cmake/layering.cmake) on fixture trees.
add_test(NAME cmake_layering_test
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering_fixtures
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/layering_test.cmake)
set_tests_properties(cmake_layering_test PROPERTIES LABELS unit TIMEOUT 60)
