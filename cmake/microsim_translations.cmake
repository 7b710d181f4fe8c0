# microsim_attach_translations(target): compiles translations/*.ts into .qm files
# embedded as Qt resources under :/i18n, and gives the project lupdate/lrelease
# targets (`cmake --build build/dev --target update_translations`) that scan
# every module with user-visible strings.
function(microsim_attach_translations target)
    file(GLOB _ts ${PROJECT_SOURCE_DIR}/translations/*.ts)
    file(GLOB_RECURSE _tr_sources ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
                                  ${PROJECT_SOURCE_DIR}/app/*.cpp)
    qt_add_translations(${target}
        TS_FILES ${_ts}
        SOURCES ${_tr_sources}
        RESOURCE_PREFIX /i18n
        LUPDATE_OPTIONS -no-obsolete -locations none)
endfunction()
