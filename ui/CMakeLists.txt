# ui: widgets, dialogs, dashboards; viewport/ holds the only Qt3D code.
# No physics and no SQL here: it shows what simcore, curriculum and db provide.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE UI_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(ui STATIC ${UI_SOURCES})
target_include_directories(ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ui
    PUBLIC Qt6::Widgets curriculum db simcore
    PRIVATE Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::3DLogic)
microsim_target_defaults(ui)
