microsim_add_test(tst_triple_buffer SOURCES tst_triple_buffer.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_stage_runner SOURCES tst_stage_runner.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_simulation_loop SOURCES tst_simulation_loop.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_recording SOURCES tst_recording.cpp LIBS simcore LABEL simcore)
