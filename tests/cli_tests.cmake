# Command-line tests (label `cli`): exit status and messages of `colibri check` and
# `colibri template`. Included from tests/CMakeLists.txt.
#
# Each tests/data/bad/*.yaml states in its header the error it must give:
#   # expect-line: N              line of the error (1-based)
#   # expect-key: dotted.key.path (absent when the error has no key, e.g. YAML syntax)
#   # expect-file: name.yaml      (when the error is in another file, e.g. a blade file)
# and `colibri check` on it must exit with status 2 and print to stderr
#   error: <file>:<N>: '<key>': ...
# Each tests/data/good/*.yaml must pass `colibri check` with status 0.
set(COLIBRI_CLI_CHECK ${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)
set(COLIBRI_CLI_DATA ${CMAKE_CURRENT_LIST_DIR}/data)
# The same environment as the other tests (colibri starts MPI/PETSc; sanitizer builds).
set(COLIBRI_CLI_ENVIRONMENT
  OMPI_MCA_ess_singleton_isolated=1
  OMPI_MCA_mca_base_component_disable_dlclose=1
  LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp
  ASAN_OPTIONS=fast_unwind_on_malloc=0:detect_leaks=1)

# Escapes the characters that are special in a CMake regex.
function(colibri_regex_escape out text)
  string(REGEX REPLACE "([][.*+?^$()|\\\\])" "\\\\\\1" escaped "${text}")
  set(${out} "${escaped}" PARENT_SCOPE)
endfunction()

function(colibri_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXPECT_RC;EXPECT_REGEX;EXPECT_STREAM" "COMMAND")
  list(JOIN arg_COMMAND "|" command)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${command}" -DEXPECT_RC=${arg_EXPECT_RC}
            "-DEXPECT_REGEX=${arg_EXPECT_REGEX}" -DEXPECT_STREAM=${arg_EXPECT_STREAM}
            -P ${COLIBRI_CLI_CHECK})
  set_tests_properties(${name} PROPERTIES LABELS cli
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    ENVIRONMENT "${COLIBRI_CLI_ENVIRONMENT}")
endfunction()

file(GLOB colibri_bad_cases CONFIGURE_DEPENDS ${COLIBRI_CLI_DATA}/bad/*.yaml)
foreach(case ${colibri_bad_cases})
  get_filename_component(name ${case} NAME_WE)
  get_filename_component(file ${case} NAME)
  set(line "")
  set(key "")
  file(STRINGS ${case} headers REGEX "^# expect-(file|line|key): ")
  foreach(header ${headers})
    if(header MATCHES "^# expect-file: (.+)$")
      set(file "${CMAKE_MATCH_1}")
    elseif(header MATCHES "^# expect-line: ([0-9]+)$")
      set(line "${CMAKE_MATCH_1}")
    elseif(header MATCHES "^# expect-key: (.+)$")
      set(key "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  if(line STREQUAL "")
    message(FATAL_ERROR "${case}: no '# expect-line: N' header")
  endif()
  colibri_regex_escape(file_regex "${file}")
  set(regex "^error: (.*/)?${file_regex}:${line}: ")
  if(NOT key STREQUAL "")
    colibri_regex_escape(key_regex "${key}")
    string(APPEND regex "'${key_regex}': ")
  endif()
  colibri_cli_test(cli_check_bad_${name}
    COMMAND $<TARGET_FILE:colibri> check ${case}
    EXPECT_RC 2 EXPECT_REGEX "${regex}" EXPECT_STREAM stderr)
endforeach()

colibri_cli_test(cli_check_missing_file
  COMMAND $<TARGET_FILE:colibri> check ${COLIBRI_CLI_DATA}/bad/no_such_case.yaml
  EXPECT_RC 2 EXPECT_REGEX "^error: .*no_such_case\\.yaml" EXPECT_STREAM stderr)

file(GLOB colibri_good_cases CONFIGURE_DEPENDS ${COLIBRI_CLI_DATA}/good/*.yaml)
foreach(case ${colibri_good_cases})
  get_filename_component(name ${case} NAME_WE)
  get_filename_component(file ${case} NAME)
  colibri_regex_escape(file_regex "${file}")
  colibri_cli_test(cli_check_good_${name}
    COMMAND $<TARGET_FILE:colibri> check ${case}
    EXPECT_RC 0 EXPECT_REGEX "ok: .*${file_regex}" EXPECT_STREAM stdout)
endforeach()

colibri_cli_test(cli_template
  COMMAND $<TARGET_FILE:colibri> template
  EXPECT_RC 0 EXPECT_REGEX "EI_flap" EXPECT_STREAM stdout)

# `colibri schema` prints every section's key table between its markers, and the checked-in
# docs/case_schema.md is what `colibri schema docs/case_schema.md` prints (issue 17).
colibri_cli_test(cli_schema
  COMMAND $<TARGET_FILE:colibri> schema
  EXPECT_RC 0 EXPECT_REGEX "<!-- schema: rotor\\.blade\\.sections\\[i\\] -->"
  EXPECT_STREAM stdout)
add_test(NAME cli_schema_doc_is_current
  COMMAND ${CMAKE_COMMAND} -DCOLIBRI=$<TARGET_FILE:colibri>
          -DDOC=${CMAKE_SOURCE_DIR}/docs/case_schema.md
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/case_schema.md
          -P ${CMAKE_CURRENT_LIST_DIR}/schema_doc_check.cmake)
set_tests_properties(cli_schema_doc_is_current PROPERTIES LABELS cli
  ENVIRONMENT "${COLIBRI_CLI_ENVIRONMENT}")
