# traces/: the trace format (FORMAT.md): a streaming writer and reader, and replay.
find_package(ZLIB REQUIRED)
add_library(bvhsim_traces STATIC src/trace_writer.cpp src/trace_reader.cpp src/trace_replay.cpp
            src/trace_frame.cpp src/trace_summary.cpp)
target_include_directories(bvhsim_traces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_traces PUBLIC bvhsim_traversal bvhsim_bvh bvhsim_timing nlohmann_json::nlohmann_json
                      PRIVATE ZLIB::ZLIB)
# GCC 12 reports false -Wstringop-overflow positives for vector<uint8_t>::insert inlined into
# the writer (GCC bug 106199).
target_compile_options(bvhsim_traces PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overflow>)
