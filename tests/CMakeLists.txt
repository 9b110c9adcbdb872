include(GoogleTest)

# Tests of the engine (physics against known answers) and of the API layer.
add_subdirectory(core)
if(TARGET flextune_api)
  add_subdirectory(api)
endif()
if(TARGET flextune_server)
  add_subdirectory(server)
endif()
if(TARGET flextune)
  add_subdirectory(reproduction)
endif()
