# host/: what the machine running bvhsim has (CPU model, vector extensions, cores, cache sizes),
# queried once; the run-time choices of the builder and the traversal read it, and the bench
# reports it (docs/traversal.md §1).
add_library(bvhsim_host STATIC src/host_properties.cpp)
target_include_directories(bvhsim_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
