# Fails when the checked-in docs/case_schema.md differs from what `colibri schema DOC` prints
# (its key tables regenerated from src/io/case_schema.cpp). A CTest helper:
#   cmake -DCOLIBRI=<colibri> -DDOC=<docs/case_schema.md> -DOUT=<generated copy>
#         -P schema_doc_check.cmake
execute_process(COMMAND ${COLIBRI} schema ${DOC}
  RESULT_VARIABLE status
  OUTPUT_FILE ${OUT}
  ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "colibri schema ${DOC}: exit status ${status}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DOC} ${OUT} RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${DOC} differs from the case schema (src/io/case_schema.cpp); the "
    "generated page is ${OUT}. Regenerate: cp ${OUT} ${DOC}")
endif()
message(STATUS "docs/case_schema.md is generated from the case schema")
