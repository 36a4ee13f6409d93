# Writes the verification table from the measured errors the suite recorded (RESULTS/*.tsv,
# one per quantity) and checks DOC against it: the same quantities, references, tolerances and
# results (the measured digits may differ in their last places between machines). With
# STALK_REGENERATE=1 in the environment it rewrites DOC instead.
file(GLOB rows "${RESULTS}/*.tsv")
list(SORT rows)
set(table "")
set(n_fail 0)
foreach(row_file IN LISTS rows)
  file(READ "${row_file}" row)
  string(STRIP "${row}" row)
  string(REPLACE "\t" ";" cells "${row}")
  list(GET cells 0 case)
  list(GET cells 1 quantity)
  list(GET cells 2 reference)
  list(GET cells 3 tolerance)
  list(GET cells 4 error)
  list(GET cells 5 result)
  string(REPLACE "|" "\\|" quantity "${quantity}")
  string(REPLACE "|" "\\|" reference "${reference}")
  if(NOT result STREQUAL "pass")
    math(EXPR n_fail "${n_fail} + 1")
  endif()
  string(APPEND table "| ${case} | ${quantity} | ${reference} | ${tolerance} | ${error} | ${result} |\n")
endforeach()
list(LENGTH rows n_rows)
if(n_rows EQUAL 0)
  message(FATAL_ERROR "no verification results under ${RESULTS}: run the suite first")
endif()
file(READ "${HEADER}" header)
set(generated "${header}\n| Case | Quantity | Reference | Tolerance | Measured error | Result |\n|---|---|---|---|---|---|\n${table}")
file(WRITE "${OUT}" "${generated}")
if(n_fail GREATER 0)
  message(FATAL_ERROR "${n_fail} verification quantities are outside their tolerance (see ${OUT})")
endif()
if("$ENV{STALK_REGENERATE}" STREQUAL "1")
  file(WRITE "${DOC}" "${generated}")
  message(STATUS "rewrote ${DOC}")
  return()
endif()
# The committed table must list the same quantities, references, tolerances and results; the
# measured digits may differ in their last places between machines (libm), so they are masked.
file(READ "${DOC}" committed)
# Rows: | case | quantity | reference | tolerance | error | result |; the middle two cells may
# hold escaped pipes, so they are matched together.
set(row_regex "\\| ([^|\n]*) \\| ([^\n]*) \\| ([^|\n]*) \\| ([^|\n]*) \\| ([^|\n]*) \\|\n")
string(REGEX REPLACE "${row_regex}" "| \\1 | \\2 | \\3 | (measured) | \\5 |\n" masked_generated
       "${generated}")
string(REGEX REPLACE "${row_regex}" "| \\1 | \\2 | \\3 | (measured) | \\5 |\n" masked_committed
       "${committed}")
if(NOT masked_generated STREQUAL masked_committed)
  message(FATAL_ERROR "${DOC} differs from the measured table ${OUT} (a quantity, reference, "
                      "tolerance or result changed); after checking the change, regenerate "
                      "with: STALK_REGENERATE=1 ctest -R verification")
endif()
if(generated STREQUAL committed)
  message(STATUS "${DOC} equals the measured table (${n_rows} quantities)")
else()
  message(STATUS "${DOC}: the same ${n_rows} quantities and results; some measured digits "
                 "differ on this machine (${OUT})")
endif()
