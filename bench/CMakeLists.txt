# Google Benchmark executable: build/bench/unfurl_bench. Tables in bench/README.md come from
# bench/run_benchmarks.sh.
add_executable(unfurl_bench
  bench_main.cpp
  bench_surface.cpp
  bench_analysis.cpp)
target_include_directories(unfurl_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(unfurl_bench PRIVATE unfurl_core benchmark::benchmark)
target_compile_options(unfurl_bench PRIVATE ${UNFURL_WARNINGS})
