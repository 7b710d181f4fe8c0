microsim_add_test(tst_cli_basics SOURCES tst_cli_basics.cpp cli_runner.h LIBS Qt6::Core LABEL integration)
add_dependencies(tst_cli_basics microsim-cli)
microsim_add_test(tst_cli_run SOURCES tst_cli_run.cpp cli_runner.h LIBS Qt6::Core LABEL integration)
add_dependencies(tst_cli_run microsim-cli)
