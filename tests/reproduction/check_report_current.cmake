# Regenerates the reproduction report and fails when it differs from the
# committed one. Run `flextune reproduce --out docs` to update it.
execute_process(COMMAND ${FLEXTUNE} reproduce --no-plots --out ${OUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "flextune reproduce failed (${status})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/reproduction.md ${COMMITTED} RESULT_VARIABLE differs)
if(NOT differs EQUAL 0)
  execute_process(COMMAND diff -u ${COMMITTED} ${OUT}/reproduction.md)
  message(FATAL_ERROR "docs/reproduction.md is not current: run `flextune reproduce --out docs` and commit the result")
endif()
