# libFuzzer targets (FLEXTUNE_FUZZ=ON, clang): each links libFuzzer's main
# with -fsanitize=fuzzer; the code under test is instrumented by the
# top-level -fsanitize=fuzzer-no-link. scripts/harden runs each one with its
# seed corpus in corpus/<name>/.
add_library(flextune_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(flextune_fuzz_support PUBLIC flextune_api PRIVATE flextune_warnings)
target_compile_definitions(flextune_fuzz_support PRIVATE FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets")

# One executable per target: fuzz_<name> from fuzz_<name>.cpp, its seeds in corpus/<name>/.
set(FLEXTUNE_FUZZ_TARGETS scenario preset static_path live)
foreach(name IN LISTS FLEXTUNE_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE flextune_fuzz_support flextune_server flextune_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets"
    FLEXTUNE_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
endforeach()
# `cmake --build <dir> --target flextune_fuzzers` builds them all (scripts/harden).
list(TRANSFORM FLEXTUNE_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE flextune_fuzz_executables)
add_custom_target(flextune_fuzzers DEPENDS ${flextune_fuzz_executables})
