# Every benchmarks/<name>_bench.cpp is one Google Benchmark binary bench-<name>, in build/<preset>/bin.
# Run them with the release preset:  cmake --workflow --preset release && build/release/bin/bench-...
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" stem ${stem})
  string(REPLACE "_" "-" stem ${stem})
  add_executable(bench-${stem} ${src})
  target_link_libraries(bench-${stem} PRIVATE rl::mdp rl::bandits rl::tabular rl::planning rl::deep
    benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(bench-${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  rl_target_warnings(bench-${stem})
  if(RL_PCH)  # one PCH for every benchmark: they share their flags
    if(NOT bench_pch_owner)
      rl_target_pch(bench-${stem} HEADERS <benchmark/benchmark.h> <Eigen/Core>)
      set(bench_pch_owner bench-${stem})
    else()
      target_precompile_headers(bench-${stem} REUSE_FROM ${bench_pch_owner})
    endif()
  endif()
endforeach()
