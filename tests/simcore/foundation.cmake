microsim_add_test(tst_vessel_builder SOURCES tst_vessel_builder.cpp LIBS simcore LABEL simcore)

# Every public simcore header must compile on its own with no Qt on the include
# path: a generated translation unit per header, built against simcore alone.
file(GLOB_RECURSE _simcore_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/simcore/include/simcore/*.h)
set(_selfcontained_sources "")
foreach(h IN LISTS _simcore_headers)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/simcore/include ${h})
    string(MAKE_C_IDENTIFIER ${rel} id)
    set(src ${CMAKE_CURRENT_BINARY_DIR}/selfcontained/${id}.cpp)
    file(CONFIGURE OUTPUT ${src} CONTENT "#include <${rel}>\n#if defined(QT_VERSION) || defined(QT_CORE_LIB)\n#error \"${rel} pulls in Qt\"\n#endif\n")
    list(APPEND _selfcontained_sources ${src})
endforeach()
add_library(simcore_headers_selfcontained OBJECT ${_selfcontained_sources})
target_link_libraries(simcore_headers_selfcontained PRIVATE simcore)
microsim_target_defaults(simcore_headers_selfcontained)

# A test that fails if any simcore source or header names a Qt header or type.
add_test(NAME simcore_no_qt
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/simcore -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt.cmake)
set_tests_properties(simcore_no_qt PROPERTIES LABELS simcore)
microsim_add_test(tst_closest_points SOURCES tst_closest_points.cpp LIBS simcore LABEL simcore)
