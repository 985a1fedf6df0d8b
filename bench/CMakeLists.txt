# Google Benchmark executable: build/bench/unfurl_bench. Tables in bench/README.md come from
# bench/run_benchmarks.sh.
add_executable(unfurl_bench
  bench_main.cpp
  bench_surface.cpp
  bench_analysis.cpp
  bench_relax.cpp
  bench_flatten.cpp)
target_include_directories(unfurl_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(unfurl_bench PRIVATE unfurl_core benchmark::benchmark)
target_compile_options(unfurl_bench PRIVATE ${UNFURL_WARNINGS})

# Relaxation study table of bench/README.md (issue 3): build/bench/relax_study.
add_executable(relax_study relax_study.cpp)
target_include_directories(relax_study PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(relax_study PRIVATE unfurl_core)
target_compile_options(relax_study PRIVATE ${UNFURL_WARNINGS})
