# Benchmarks: built with the tests but not registered with ctest (run them by hand, in a
# Release build: cmake --build build --target hygear_bench && build/bin/hygear_bench).
add_executable(hygear_bench bench_transient.cpp)
target_link_libraries(hygear_bench PRIVATE hygear_analyses)
target_compile_definitions(hygear_bench PRIVATE HYGEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(hygear_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# One eigen solve per process, for tests/benchmarks/bench_slepc_modal.sh.
add_executable(hygear_bench_modal bench_modal.cpp)
target_link_libraries(hygear_bench_modal PRIVATE hygear_analyses)
set_target_properties(hygear_bench_modal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
