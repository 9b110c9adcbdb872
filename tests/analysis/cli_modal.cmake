# `flextune modal` on any arm (issue 14 point 5): on the paper's robot by
# default, the two modes against q2 (22.83 and 62.23 Hz at -90 deg, the
# modes docs/model.md quotes for the paper's start); on the three-joint
# robot of presets/robots/planar-3r.json, three modes against joint 3 at a
# given pose; a pose of the wrong size and a joint that does not exist exit
# with status 2 naming the option.
# cmake -DFLEXTUNE=<binary> -DROBOTS=<robots dir> -P cli_modal.cmake
execute_process(COMMAND ${FLEXTUNE} modal --from -90 --to -90 --step 1 RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "q2 \\(deg\\) +f1 \\(Hz\\) +f2 \\(Hz\\)\n +-90.0 +22.83 +62.23\n")
  message(FATAL_ERROR "modal: exit ${rc}\n${out}\n${err}")
endif()

execute_process(COMMAND ${FLEXTUNE} modal --robots ${ROBOTS} --robot planar-3r --joint 3 --pose 90,-90,0 --from 0 --to 30
                        --step 30 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "q3 \\(deg\\) +f1 \\(Hz\\) +f2 \\(Hz\\) +f3 \\(Hz\\)\n +0.0 +[0-9.]+ +[0-9.]+ +[0-9.]+\n +30.0 +[0-9.]+ +[0-9.]+ +[0-9.]+\n")
  message(FATAL_ERROR "modal, three joints: exit ${rc}\n${out}\n${err}")
endif()

execute_process(COMMAND ${FLEXTUNE} modal --robots ${ROBOTS} --robot planar-3r --pose 1,2 RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--pose = 2 entries: must have one per joint \\(3\\)")
  message(FATAL_ERROR "modal --pose 1,2: exit ${rc}, stderr: ${err}")
endif()
execute_process(COMMAND ${FLEXTUNE} modal --joint 3 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--joint = 3: must be in \\[1, 2\\]")
  message(FATAL_ERROR "modal --joint 3: exit ${rc}, stderr: ${err}")
endif()
