microsim_add_test(tst_stitch_log SOURCES tst_stitch_log.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_scene_jitter SOURCES tst_scene_jitter.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_attempt_validity SOURCES tst_attempt_validity.cpp LIBS simcore LABEL simcore)
