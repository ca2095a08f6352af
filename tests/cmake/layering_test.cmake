# Tests of cmake/layering.cmake on small fixture trees (run by CTest in script mode):
# an #include that goes up the layers and a link that goes up are rejected with the file or
# target that causes them; the same trees without the violation pass.
#   cmake -DSOURCE_DIR=<bvhsim source> -DWORK=<scratch folder> -P layering_test.cmake
cmake_minimum_required(VERSION 3.25)

function(write_fixture root violating)
  file(REMOVE_RECURSE ${root})
  file(WRITE ${root}/scene/include/bvhsim/scene/scene.h "#pragma once\n")
  file(WRITE ${root}/render/include/bvhsim/render/image.h "#pragma once\n#include \"bvhsim/scene/scene.h\"\n")
  set(text "#include \"bvhsim/scene/scene.h\"\n")
  if(violating)
    string(APPEND text "#include \"bvhsim/render/image.h\"\n")
  endif()
  file(WRITE ${root}/scene/src/scene.cpp "${text}")
endfunction()

function(expect_check root should_pass expected_text)
  execute_process(COMMAND ${CMAKE_COMMAND} -DBVHSIM_SOURCE_DIR=${root}
                          -P ${SOURCE_DIR}/cmake/check_layering.cmake
                  RESULT_VARIABLE result ERROR_VARIABLE errors OUTPUT_QUIET)
  if(should_pass AND NOT result EQUAL 0)
    message(FATAL_ERROR "a clean tree was rejected:\n${errors}")
  endif()
  if(NOT should_pass)
    if(result EQUAL 0)
      message(FATAL_ERROR "an upward #include was accepted")
    endif()
    string(FIND "${errors}" "${expected_text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the rejection does not name the violation '${expected_text}':\n${errors}")
    endif()
  endif()
endfunction()

# Includes: scene may not include render; render may include scene.
write_fixture(${WORK}/includes ON)
expect_check(${WORK}/includes OFF
             "scene/src/scene.cpp: includes \"bvhsim/render/image.h\" of render, but scene may use only: image_codecs")
write_fixture(${WORK}/includes OFF)
expect_check(${WORK}/includes ON "")

# Links: a configure of a project with two libraries, scene linking render.
foreach(violating ON OFF)
  set(project ${WORK}/links_${violating})
  write_fixture(${project} OFF)
  set(link "")
  if(violating)
    set(link "target_link_libraries(fixture_scene INTERFACE fixture_render)")
  endif()
  file(WRITE ${project}/CMakeLists.txt "cmake_minimum_required(VERSION 3.25)
project(fixture LANGUAGES NONE)
include(${SOURCE_DIR}/cmake/layering.cmake)
include(${SOURCE_DIR}/cmake/layers.cmake)
add_library(fixture_scene INTERFACE)
target_include_directories(fixture_scene INTERFACE \${PROJECT_SOURCE_DIR}/scene/include)
add_library(fixture_render INTERFACE)
target_include_directories(fixture_render INTERFACE \${PROJECT_SOURCE_DIR}/render/include)
target_link_libraries(fixture_render INTERFACE fixture_scene)
${link}
bvhsim_check_links(\${PROJECT_SOURCE_DIR})
")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${project} -B ${project}/build
                  RESULT_VARIABLE result ERROR_VARIABLE errors OUTPUT_QUIET)
  if(violating AND result EQUAL 0)
    message(FATAL_ERROR "an upward link was accepted")
  endif()
  if(violating)
    string(FIND "${errors}" "fixture_scene (scene) links fixture_render of render" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the rejection does not name the link:\n${errors}")
    endif()
  elseif(NOT result EQUAL 0)
    message(FATAL_ERROR "a downward link was rejected:\n${errors}")
  endif()
endforeach()
