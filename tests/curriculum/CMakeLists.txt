microsim_add_test(tst_scene_loader SOURCES tst_scene_loader.cpp LIBS curriculum LABEL curriculum)
microsim_add_test(tst_lesson SOURCES tst_lesson.cpp LIBS curriculum LABEL curriculum)
microsim_add_test(tst_script_loader SOURCES tst_script_loader.cpp LIBS curriculum LABEL curriculum)
microsim_add_test(tst_knot_tying_loader SOURCES tst_knot_tying_loader.cpp LIBS curriculum LABEL curriculum)
