# Google Benchmark programs; results and the commands that give them are
# recorded in docs/benchmarks.md.
add_executable(flextune_simulation_benchmark simulation_benchmark.cpp cvode_floor_benchmark.cpp kdl_floor_benchmark.cpp)
target_compile_definitions(flextune_simulation_benchmark PRIVATE FLEXTUNE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
target_link_libraries(flextune_simulation_benchmark PRIVATE flextune_api benchmark::benchmark flextune_warnings)

add_executable(flextune_table5_benchmark table5_benchmark.cpp)
target_compile_definitions(flextune_table5_benchmark PRIVATE FLEXTUNE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
target_link_libraries(flextune_table5_benchmark PRIVATE flextune_api flextune_reproduction benchmark::benchmark_main
                      flextune_warnings)

# Live sessions against the real binary (docs/benchmarks.md, "Live dashboard").
add_executable(flextune_live_benchmark live_benchmark.cpp ${PROJECT_SOURCE_DIR}/tests/server/live_client.cpp
               ${PROJECT_SOURCE_DIR}/tests/server/http_client.cpp ${PROJECT_SOURCE_DIR}/tests/server/test_support.cpp
               ${PROJECT_SOURCE_DIR}/tests/server/server_process.cpp)
target_include_directories(flextune_live_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/server)
target_compile_definitions(flextune_live_benchmark PRIVATE FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets"
                           FLEXTUNE_WEB_DIR="${PROJECT_SOURCE_DIR}/web" FLEXTUNE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs" FLEXTUNE_BINARY="$<TARGET_FILE:flextune>")
target_link_libraries(flextune_live_benchmark PRIVATE flextune_server CLI11::CLI11 flextune_warnings)
add_dependencies(flextune_live_benchmark flextune)

# Stability maps from the linearised loop (docs/benchmarks.md, "Stability map").
add_executable(flextune_stability_map_benchmark stability_map_benchmark.cpp)
target_compile_definitions(flextune_stability_map_benchmark PRIVATE FLEXTUNE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
target_link_libraries(flextune_stability_map_benchmark PRIVATE flextune_api benchmark::benchmark_main flextune_warnings)
