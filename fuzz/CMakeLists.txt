# Fuzz targets (fuzz_*.cpp). With BVHSIM_FUZZ (clang): libFuzzer executables, run by
# scripts/fuzz. In every build: replay executables that run each target once on every file of
# its corpus (fuzz/corpus/<target>/: seeds and every crash input found), as CTest tests.
set(BVHSIM_FUZZ_TARGETS isa_vector trace_reader gltf_loader)
set(fuzz_libs_isa_vector bvhsim_isa_json)
set(fuzz_libs_trace_reader bvhsim_traces)
set(fuzz_libs_gltf_loader bvhsim_scene)
foreach(target ${BVHSIM_FUZZ_TARGETS})
  if(BVHSIM_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}})
  endif()
  add_executable(fuzz_replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE ${fuzz_libs_${target}})
  if(BVHSIM_BUILD_TESTS)
    add_test(NAME fuzz_corpus_${target} COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS unit
                         ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
  endif()
endforeach()
