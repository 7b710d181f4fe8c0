find_program(LUPDATE NAMES lupdate HINTS /usr/lib/qt6/bin ${QT6_INSTALL_PREFIX}/${QT6_INSTALL_BINS} REQUIRED)
add_test(NAME translations_complete
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}
                 -DLUPDATE=${LUPDATE} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake)
set_tests_properties(translations_complete PROPERTIES LABELS ui)

microsim_add_test(tst_login_dialog SOURCES tst_login_dialog.cpp LIBS ui LABEL ui GUI)
microsim_add_test(tst_viewport_widget SOURCES tst_viewport_widget.cpp LIBS ui LABEL ui GUI)
microsim_add_test(tst_translations SOURCES tst_translations.cpp LIBS ui LABEL ui GUI)
microsim_attach_translations(tst_translations)
microsim_add_test(tst_main_window SOURCES tst_main_window.cpp LIBS ui LABEL ui GUI)
microsim_add_test(tst_viewport_stereo SOURCES tst_viewport_stereo.cpp LIBS ui LABEL ui GUI)
microsim_add_test(tst_viewport_frames SOURCES tst_viewport_frames.cpp LIBS ui LABEL ui GUI)
microsim_add_test(tst_viewport_geometry SOURCES tst_viewport_geometry.cpp LIBS ui LABEL ui)
microsim_add_test(tst_hud_panel SOURCES tst_hud_panel.cpp LIBS ui LABEL ui GUI)
microsim_add_test(tst_idle_lock SOURCES tst_idle_lock.cpp ui_test_util.h LIBS ui LABEL ui GUI)
microsim_add_test(tst_admin_menu SOURCES tst_admin_menu.cpp ui_test_util.h LIBS ui LABEL ui GUI)
