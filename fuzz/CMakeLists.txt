# libFuzzer targets, one per fuzz_*.cpp (COLIBRI_FUZZ=ON; run by scripts/fuzz.sh).
file(GLOB COLIBRI_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${COLIBRI_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${COLIBRI_WARNINGS})
  target_link_libraries(${name} PRIVATE colibri_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
