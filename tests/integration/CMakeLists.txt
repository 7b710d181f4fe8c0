microsim_add_test(tst_cli_basics SOURCES tst_cli_basics.cpp cli_runner.h LIBS Qt6::Core LABEL integration)
add_dependencies(tst_cli_basics microsim-cli)
microsim_add_test(tst_cli_run SOURCES tst_cli_run.cpp cli_runner.h LIBS Qt6::Core LABEL integration)
add_dependencies(tst_cli_run microsim-cli)
microsim_add_test(tst_golden SOURCES tst_golden.cpp golden_runs.h cli_runner.h LIBS Qt6::Core LABEL integration)
add_dependencies(tst_golden microsim-cli)
# The exercise end to end through microsim-cli on the shipped scene (issue #7). The expert
# and the novices are separate ctest entries so that they run in parallel; COST makes
# ctest start them first on a clone without timing history.
microsim_add_test(tst_anastomosis SOURCES tst_anastomosis.cpp cli_runner.h LIBS Qt6::Core LABEL integration TIMEOUT 1800
                  ARGS expertStitchesPerpendicularAtTheBite)
add_dependencies(tst_anastomosis microsim-cli)
add_test(NAME tst_anastomosis_novices COMMAND tst_anastomosis eachNoviceIsFlaggedByItsMetric)
set_tests_properties(tst_anastomosis_novices PROPERTIES LABELS integration TIMEOUT 1800
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=1800000")
set_tests_properties(tst_anastomosis tst_anastomosis_novices PROPERTIES COST 1000)
