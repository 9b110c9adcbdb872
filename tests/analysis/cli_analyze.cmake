# `flextune analyze` on the paper's first screen (presets/paper-claim.json,
# the commands of docs/analysis.md): the linearised closed loops say what
# the simulation shows (MBC and the slow rigid law stable, the fast rigid law
# and feedforward + PD unstable when sampled), the JSON carries the same
# verdicts, a point outside the move exits with status 2 naming it, and
# --margins prints each loop's margins.
# cmake -DFLEXTUNE=<binary> -DPRESETS=<presets dir> -P cli_analyze.cmake
execute_process(COMMAND ${FLEXTUNE} analyze ${PRESETS}/paper-claim.json RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze: exit ${rc}\n${out}\n${err}")
endif()
foreach(expect "MBC \\(sampled, tick 0.0001 s\\)[^\n]*: stable" "Rigid \\(sampled[^\n]*: UNSTABLE"
        "Rigid, tr5 0.3846 s \\(sampled[^\n]*: stable" "Feedforward \\(sampled[^\n]*: UNSTABLE"
        "held G2 \\(N m\\) 0\\.4")
  if(NOT out MATCHES "${expect}")
    message(FATAL_ERROR "analyze: the output lacks '${expect}'\n${out}")
  endif()
endforeach()

execute_process(COMMAND ${FLEXTUNE} analyze ${PRESETS}/paper-claim.json --json --matrix RESULT_VARIABLE rc
                OUTPUT_VARIABLE json ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze --json: exit ${rc}\n${err}")
endif()
string(JSON laws LENGTH "${json}" laws)
if(NOT laws EQUAL 4)
  message(FATAL_ERROR "analyze --json: ${laws} laws, expected 4")
endif()
set(expected_stable ON OFF ON OFF)
foreach(i RANGE 3)
  string(JSON stable GET "${json}" laws ${i} stable)
  list(GET expected_stable ${i} expected)
  if(NOT stable STREQUAL expected)
    message(FATAL_ERROR "analyze --json: law ${i} stable = ${stable}, expected ${expected}")
  endif()
  string(JSON states LENGTH "${json}" laws ${i} states)
  string(JSON rows LENGTH "${json}" laws ${i} matrix)
  if(NOT states EQUAL rows)
    message(FATAL_ERROR "analyze --json: law ${i} has ${states} state names and ${rows} matrix rows")
  endif()
endforeach()

execute_process(COMMAND ${FLEXTUNE} analyze ${PRESETS}/paper-claim.json --at-time 100 RESULT_VARIABLE rc
                ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "point.move_time_s = 100: must lie within the move")
  message(FATAL_ERROR "analyze --at-time 100: exit ${rc}, stderr: ${err}")
endif()

# --margins: the slow rigid law's loops have margins (its sampled phase
# crossover is at the Nyquist frequency, the held torques' alternation);
# an unstable loop has none.
execute_process(COMMAND ${FLEXTUNE} analyze ${PRESETS}/paper-claim.json --margins RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze --margins: exit ${rc}\n${out}\n${err}")
endif()
foreach(expect "Rigid, tr5 0.3846 s[^\n]*\n(  [^\n]*\n)*  loop broken at joint 1's motor torque: gain margin 4\\.9 dB at 5000 Hz"
        "no margins \\(the closed loop is unstable\\)")
  if(NOT out MATCHES "${expect}")
    message(FATAL_ERROR "analyze --margins: the output lacks '${expect}'\n${out}")
  endif()
endforeach()
