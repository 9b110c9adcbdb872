# The HTTP server (Boost.Beast): listener, session, and request handlers that
# are plain functions (Response handle(const Request&, Context&)), testable
# without sockets. Simulations run on a worker pool, never on I/O threads.
find_package(spdlog REQUIRED)   # Debian's libspdlog-dev (with libfmt-dev)
find_package(Threads REQUIRED)

add_library(flextune_server STATIC
  src/access_token.cpp
  src/analysis_handler.cpp
  src/atomic_file.cpp
  src/comparison_handler.cpp
  src/content_hash.cpp
  src/context.cpp
  src/health_handler.cpp
  src/identification_handler.cpp
  src/host_check.cpp
  src/http_session.cpp
  src/listener.cpp
  src/live_admission.cpp
  src/live_messages.cpp
  src/live_player.cpp
  src/live_replies.cpp
  src/live_run.cpp
  src/live_session.cpp
  src/mime_types.cpp
  src/modal_handler.cpp
  src/open_file_limit.cpp
  src/preconditions.cpp
  src/preset_handlers.cpp
  src/preset_store.cpp
  src/problem.cpp
  src/request_checks.cpp
  src/request_log.cpp
  src/request_target.cpp
  src/request_work.cpp
  src/law_handler.cpp
  src/robot_handlers.cpp
  src/result_cache.cpp
  src/router.cpp
  src/scenario_input.cpp
  src/shaper_handler.cpp
  src/server.cpp
  src/sensitivity_handler.cpp
  src/series_decimation.cpp
  src/simulation_handler.cpp
  src/static_files.cpp
  src/versioned_page.cpp
  src/transfer_coding.cpp
)
target_include_directories(flextune_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flextune_server
  PUBLIC flextune_api Boost::headers spdlog::spdlog Threads::Threads
  PRIVATE flextune_warnings)
flextune_precompile(flextune_server ${FLEXTUNE_PCH_SERVER})
# Where the web front end lives, for the default of `flextune serve --web-dir`.
set(FLEXTUNE_WEB_DIR ${PROJECT_SOURCE_DIR}/web CACHE INTERNAL "Static files served by flextune serve")
