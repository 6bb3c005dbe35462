# Speed is measured here, never by timed assertions in tests: `build/bin/radiant-bench`.
find_package(benchmark REQUIRED)
add_executable(radiant-bench bench_scenes.cpp bench_rays.cpp bench_embree.cpp bench_bsdf.cpp)
target_link_libraries(radiant-bench PRIVATE radiant::core embree benchmark::benchmark_main)
target_compile_definitions(radiant-bench PRIVATE RADIANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
get_property(plugins GLOBAL PROPERTY RADIANT_PLUGINS)
add_dependencies(radiant-bench ${plugins})
