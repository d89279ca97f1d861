foreach(name bench_fan_plot bench_march bench_work_precision bench_hover bench_step_transition
             bench_periodic bench_startup)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${COLIBRI_WARNINGS})
  target_link_libraries(${name} PRIVATE colibri_core)
endforeach()
