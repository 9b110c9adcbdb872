# The reproduction study of the paper (used by `flextune reproduce` and bench/).
add_library(flextune_reproduction report.cpp plots.cpp reproduction.cpp linear_checks.cpp beyond_paper.cpp shaper_table.cpp)
target_include_directories(flextune_reproduction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flextune_reproduction PUBLIC flextune_core PRIVATE flextune_warnings)
