# microsim_add_test(tst_name SOURCES ... [LIBS ...] LABEL module [GUI] [TIMEOUT s] [ARGS ...])
#
# ARGS are passed to the test executable (e.g. QtTest function names, so that one
# long test file can be split into ctest entries that run in parallel).
#
# One call per tst_<thing>.cpp. GUI tests (anything that opens a window or a Qt3D
# scene) run under xvfb-run: Qt3D crashes on the offscreen platform but works on
# Xvfb with Mesa. Non-GUI tests get the offscreen platform so they never need a
# display.

find_program(XVFB_RUN xvfb-run)

function(microsim_add_test name)
    cmake_parse_arguments(T "GUI" "LABEL;TIMEOUT" "SOURCES;LIBS;ARGS" ${ARGN})
    if(NOT T_LABEL)
        message(FATAL_ERROR "microsim_add_test(${name}): LABEL is required")
    endif()
    add_executable(${name} ${T_SOURCES})
    set_target_properties(${name} PROPERTIES AUTOMOC ON AUTORCC ON)
    microsim_target_defaults(${name})
    target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
    target_compile_definitions(${name} PRIVATE
        MICROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        MICROSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 300)
    endif()
    # Sanitized builds run the physics 5-15x slower: give them (and QtTest's own
    # per-function watchdog) room instead of failing on time.
    string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
    if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}" MATCHES "-fsanitize=")
        math(EXPR T_TIMEOUT "${T_TIMEOUT} * 12")
    endif()
    # QtTest's own per-function watchdog (300 s) would kill a long physics function on a
    # loaded machine before ctest's timeout: the test's timeout is the one limit.
    math(EXPR _function_ms "${T_TIMEOUT} * 1000")
    set(_watchdog_env QTEST_FUNCTION_TIMEOUT=${_function_ms})
    if(T_GUI)
        if(NOT XVFB_RUN)
            message(FATAL_ERROR "xvfb-run is needed for GUI test ${name} (Debian package xvfb)")
        endif()
        add_test(NAME ${name}
                 COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24 +extension GLX"
                         $<TARGET_FILE:${name}> ${T_ARGS})
    else()
        add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
        set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT QT_QPA_PLATFORM=offscreen)
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT})
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT ${_watchdog_env})
endfunction()
