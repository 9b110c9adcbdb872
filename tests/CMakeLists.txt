include(GoogleTest)

# Tests of the engine (physics against known answers) and of the API layer.
add_subdirectory(core)
add_subdirectory(identification)
if(TARGET flextune_api)
  add_subdirectory(api)
endif()
if(TARGET flextune_server)
  add_subdirectory(server)
  add_subdirectory(load)  # load and faults against the real binary (docs/reliability.md)
endif()
if(TARGET flextune)
  add_subdirectory(reproduction)
  add_subdirectory(web)  # the dashboard: node unit tests and browser tests
endif()
if(FLEXTUNE_FUZZ)
  add_subdirectory(fuzz)
endif()
