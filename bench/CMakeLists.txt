add_executable(bench_fan_plot bench_fan_plot.cpp)
target_compile_options(bench_fan_plot PRIVATE ${COLIBRI_WARNINGS})
target_link_libraries(bench_fan_plot PRIVATE colibri_core)
