find_package(GTest REQUIRED)

# One executable per test file; all its cases run in one process (PETSc/MPI start-up is
# paid once per file, deps.md section 5). Label from the file name prefix:
# unit_*, conformance_*, verification_*, validation_*, cli_*.
file(GLOB COLIBRI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER COLIBRI_TEST_SOURCES EXCLUDE REGEX "test_main.cpp$")
foreach(src ${COLIBRI_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} test_main.cpp)
  target_compile_options(${name} PRIVATE ${COLIBRI_WARNINGS})
  target_link_libraries(${name} PRIVATE colibri_core GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  string(REGEX MATCH "^[a-z]+" label ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    ENVIRONMENT "OMPI_MCA_ess_singleton_isolated=1;OMPI_MCA_mca_base_component_disable_dlclose=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;ASAN_OPTIONS=fast_unwind_on_malloc=0:detect_leaks=1")
endforeach()

# Command-line tests (exit status and messages) are added in cli_tests.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake OPTIONAL)

# Every case in cases/ runs end to end through the command line (results in the build dir).
file(GLOB COLIBRI_CASES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/*.yaml)
foreach(case ${COLIBRI_CASES})
  get_filename_component(name ${case} NAME_WE)
  colibri_cli_test(cli_case_${name}
    COMMAND $<TARGET_FILE:colibri> run ${case} --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/${name}.h5
            --summary ${CMAKE_CURRENT_BINARY_DIR}/${name}.json
    EXPECT_RC 0 EXPECT_REGEX "equilibrium: converged|analysis: march, completed|periodic orbit: mu" EXPECT_STREAM stdout)
endforeach()
# A failing analysis (the roll-up with too few continuation steps allowed) exits with 1,
# says why, and keeps the file.
colibri_cli_test(cli_run_failure_is_reported
  COMMAND $<TARGET_FILE:colibri> run ${CMAKE_CURRENT_SOURCE_DIR}/data/run/rollup_no_steps.yaml --quiet
          --output ${CMAKE_CURRENT_BINARY_DIR}/rollup_no_steps.h5
  EXPECT_RC 1 EXPECT_REGEX "error: equilibrium at omega = 0 rad/s .*did not converge" EXPECT_STREAM stderr)

# Sweeps spread over MPI ranks give one process's numbers (rotor issue): a ground-resonance
# sweep with bisection (multiblade route), an aeroelastic fan plot (continuation chains), a
# collective sweep (continued along the operating point) and a trim sweep (orbits gathered).
find_program(COLIBRI_MPIRUN NAMES mpirun mpiexec)
if(COLIBRI_MPIRUN)
  foreach(case hammond1974_ground_resonance_undamped hover_aeroelastic_fan_plot
          ground_resonance_damper_sweep hover_collective_sweep rigid_rotor_trim_sweep)
    add_test(NAME cli_mpi_same_numbers_${case}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_numbers.sh $<TARGET_FILE:colibri>
              ${CMAKE_SOURCE_DIR}/cases/${case}.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi)
    set_tests_properties(cli_mpi_same_numbers_${case} PROPERTIES LABELS cli
      PASS_REGULAR_EXPRESSION "agree \\(every number within 1e-09 relative\\)")
  endforeach()
endif()

# Every case keeps the summary recorded before the operating-point refactor (issue 17):
# tests/data/summaries, every number within 1e-7 relative or 1e-9 absolute.
file(GLOB COLIBRI_CASES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/*.yaml)
foreach(case_file ${COLIBRI_CASES})
  get_filename_component(case ${case_file} NAME_WE)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/data/summaries/${case}.json)
    add_test(NAME cli_case_summary_${case}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/case_summary.sh $<TARGET_FILE:colibri>
              ${CMAKE_SOURCE_DIR} ${case} ${CMAKE_CURRENT_BINARY_DIR}/case_summaries)
    set_tests_properties(cli_case_summary_${case} PROPERTIES LABELS cli
      PASS_REGULAR_EXPRESSION "agree \\(every number within 1e-07 relative or 1e-09 absolute\\)")
  endif()
endforeach()

# Dependencies point one way (docs/architecture.md): every #include under src/ follows the
# layer order in tests/include_layers.py, and the check fails on a planted back edge.
# Debian's /usr/bin/python3, as for the summary comparison (tests/case_summary.sh).
find_program(COLIBRI_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME unit_include_layers
  COMMAND ${COLIBRI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py ${CMAKE_SOURCE_DIR}/src)
add_test(NAME unit_include_layers_catches_back_edge
  COMMAND ${COLIBRI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/include_layers_planted.py)
set_tests_properties(unit_include_layers unit_include_layers_catches_back_edge PROPERTIES
  LABELS unit)

# A broken C81 table is bad input (exit 2, naming the table's file and line) in every
# analysis: the model is built once, before the first point (issue 17).
file(GLOB COLIBRI_BROKEN_C81_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_c81/*.yaml)
foreach(case_file ${COLIBRI_BROKEN_C81_CASES})
  get_filename_component(case ${case_file} NAME_WE)
  colibri_cli_test(cli_broken_c81_${case}
    COMMAND $<TARGET_FILE:colibri> run ${case_file} --quiet
            --output ${CMAKE_CURRENT_BINARY_DIR}/broken_c81_${case}.h5
    EXPECT_RC 2 EXPECT_REGEX "broken\\.c81:5: column 10: 'x\\.yz' is not a number" EXPECT_STREAM stderr)
endforeach()
