# Google Benchmark benchmarks (scripts/bench runs them and writes out/bench/summary.json).
find_package(benchmark REQUIRED)
add_executable(bvhsim_bench bench_fixtures.cpp host_context.cpp instruction_bench.cpp traversal_bench.cpp build_bench.cpp
                            trace_bench.cpp timing_bench.cpp frame_timing_bench.cpp)
target_link_libraries(bvhsim_bench PRIVATE bvhsim_timing bvhsim_traversal bvhsim_lod bvhsim_embree_tracer bvhsim_traces
                                           bvhsim_bvh bvhsim_scene benchmark::benchmark benchmark::benchmark_main)
# The frame timing benchmark runs the bvhsim executable of the same build.
add_dependencies(bvhsim_bench bvhsim)
