# The CLI on the example files of docs/identification (the commands of
# docs/identification.md): each identification succeeds and writes a robot
# file, a bad CSV exits with status 2 naming the line and the column, and the
# generator still writes the committed geometric and modal examples.
# cmake -DFLEXTUNE=<binary> -DDOCS=<docs/identification> -DWORK=<scratch dir> -P cli_examples.cmake
file(MAKE_DIRECTORY ${WORK})

function(run_ok expect)
  execute_process(COMMAND ${FLEXTUNE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "flextune ${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  if(NOT out MATCHES "${expect}")
    message(FATAL_ERROR "flextune ${ARGN}: output lacks '${expect}'\n${out}")
  endif()
endfunction()

run_ok("L1_m +0\\.3245" identify geometric ${DOCS}/geometric.csv --out ${WORK}/geometric.json)
run_ok("alpha_kg_m2 +1\\.43" identify dynamic ${DOCS}/dynamic.csv --torque-constant 5 2.5 --out ${WORK}/dynamic.json)
run_ok("k1_N_m_per_rad +131141" identify modal ${DOCS}/paper-table1.csv --out ${WORK}/modal.json)
run_ok("k1_N_m_per_rad +12476" identify modal ${DOCS}/modal-generated.csv)
foreach(kind geometric dynamic modal)
  file(READ ${WORK}/${kind}.json robot)
  if(NOT robot MATCHES "\"id\": \"scara-s600-identified\"")
    message(FATAL_ERROR "${kind}: the robot file has no id\n${robot}")
  endif()
endforeach()

# The identified robot is a valid base for the next fit.
run_ok("k1_N_m_per_rad" identify modal ${DOCS}/paper-table1.csv --base ${WORK}/dynamic.json)

file(WRITE ${WORK}/bad.csv "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20,abc,,\n")
execute_process(COMMAND ${FLEXTUNE} identify modal ${WORK}/bad.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "line 2, column f2_Hz = \"abc\": must be a number")
  message(FATAL_ERROR "bad CSV: exit ${rc}, stderr: ${err}")
endif()

foreach(kind geometric modal)
  set(name ${kind})
  if(kind STREQUAL "modal")
    set(name modal-generated)
  endif()
  run_ok("wrote" identify generate ${kind} --out ${WORK}/${name}.csv)
  file(READ ${WORK}/${name}.csv generated)
  file(READ ${DOCS}/${name}.csv committed)
  if(NOT generated STREQUAL committed)
    message(FATAL_ERROR "docs/identification/${name}.csv is not what `flextune identify generate ${kind}` writes")
  endif()
endforeach()
