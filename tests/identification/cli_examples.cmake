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

# issue 13, item 7: a BOM is named as such (the header would print as the
# expected one), a timing jitter names the file line; item 6: an oversized
# file is refused from its size, before it is read.
function(run_refused file expect)
  execute_process(COMMAND ${FLEXTUNE} identify ${ARGN} ${file} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${expect}")
    message(FATAL_ERROR "flextune identify ${ARGN} ${file}: exit ${rc}, stderr: ${err}")
  endif()
endfunction()
string(ASCII 239 b1)
string(ASCII 187 b2)
string(ASCII 191 b3)
file(WRITE ${WORK}/bom.csv "${b1}${b2}${b3}q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20,80,,\n90,30,75,,\n")
run_refused(${WORK}/bom.csv "line 1 \\(header\\) = a UTF-8 byte order mark \\(bytes EF BB BF\\) before the header" modal)
set(rows "motion,kind,t_s,q1_rad,q2_rad,i1_A,i2_A\n")
foreach(i RANGE 0 99)
  set(t "0.${i}")
  if(i LESS 10)
    set(t "0.0${i}")
  endif()
  if(i EQUAL 50)
    set(t "0.503")  # 3 ms late on a 10 ms period: line 52 (header on line 1)
  endif()
  string(APPEND rows "0,low_speed,${t},0,0,0,0\n")
endforeach()
file(WRITE ${WORK}/jitter.csv "${rows}")
run_refused(${WORK}/jitter.csv "line 52, column t_s \\(motion 0, sample 50\\) = 0\\.503: samples must be uniform" dynamic --torque-constant 5 2.5)
string(REPEAT "#" 1000 comment)
string(REPEAT "${comment}\n" 17000 big)  # 17 017 000 bytes, above 16 MiB
file(WRITE ${WORK}/big.csv "${big}")
run_refused(${WORK}/big.csv "DATA = .*big\\.csv: 17017000 bytes: must be at most 16777216 bytes" modal)
file(REMOVE ${WORK}/big.csv)

# issue 13, item 4: rows at 0 and 26 deg pass the configuration rule, but
# with 0.5 Hz of noise (generate_modal, seed 1, paper robot) a second
# stiffness pair fits nearly as well: the CLI prints the warning, --json
# carries it.
file(WRITE ${WORK}/ambiguous.csv "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20.464,91.0566,,\n26,21.2224,84.0925,,\n")
run_ok("Warnings:\n  - the data have two answers: k1 = 5333[0-9.]+, k2 = 2836" identify modal ${WORK}/ambiguous.csv)
run_ok("\"warnings\": \\[\n *\"the data have two answers" identify modal ${WORK}/ambiguous.csv --json)
run_ok("\"warnings\": \\[\\]" identify modal ${DOCS}/paper-table1.csv --json)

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
