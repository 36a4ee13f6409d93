# Builds every ```yaml block of DOC that starts with "name:" (a specimen) with STALK, checks
# every such block with `load_cases:` (a study) with `stalk study --check`, and those that also
# have `targets:` (a calibration) with `stalk calibrate --check`, so the examples in the docs
# cannot rot. Blocks are written under WORK, beside the measured curves of tests/calibrate (a
# calibration example may name tension_rep1.csv).
file(READ "${DOC}" text)
string(REGEX MATCHALL "```yaml\nname:[^`]*```" blocks "${text}")
list(LENGTH blocks n)
if(n EQUAL 0)
  message(FATAL_ERROR "no specimen example found in ${DOC}")
endif()
file(REMOVE_RECURSE "${WORK}")
set(k 0)
foreach(block IN LISTS blocks)
  string(REGEX REPLACE "^```yaml\n" "" yaml "${block}")
  string(REGEX REPLACE "```$" "" yaml "${yaml}")
  file(WRITE "${WORK}/example${k}.yaml" "${yaml}")
  if(yaml MATCHES "\nload_cases:" AND yaml MATCHES "\n +targets:")
    file(COPY "${CMAKE_CURRENT_LIST_DIR}/calibrate/tension_rep1.csv"
              "${CMAKE_CURRENT_LIST_DIR}/calibrate/tension_rep2.csv" DESTINATION "${WORK}")
    set(command calibrate "${WORK}/example${k}.yaml" --check)
  elseif(yaml MATCHES "\nload_cases:")
    set(command study "${WORK}/example${k}.yaml" --check)
  else()
    set(command build "${WORK}/example${k}.yaml" --out "${WORK}/out${k}")
  endif()
  execute_process(COMMAND "${STALK}" ${command}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "example ${k} of ${DOC} fails (${rc}): ${err}")
  endif()
  message(STATUS "example ${k}: ${out}")
  math(EXPR k "${k} + 1")
endforeach()
