# app: the two executables. Wiring only.
set(CMAKE_AUTOMOC ON)

# microsim-cli: headless, no display needed. Commands in cli/ register themselves,
# so they are compiled straight into the executable (never through a static
# library, whose unreferenced objects the linker would drop).
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp cli/*.h)
add_executable(microsim-cli cli_main.cpp ${CLI_SOURCES})
target_link_libraries(microsim-cli PRIVATE simcore curriculum db Qt6::Core)
target_compile_definitions(microsim-cli PRIVATE MICROSIM_VERSION_STRING="${PROJECT_VERSION}")
if(TARGET microsim_bench)
    target_link_libraries(microsim-cli PRIVATE microsim_bench)
    target_compile_definitions(microsim-cli PRIVATE MICROSIM_HAVE_BENCH)
endif()
microsim_target_defaults(microsim-cli)

if(MICROSIM_BUILD_GUI)
    add_executable(microsim gui_main.cpp)
    target_link_libraries(microsim PRIVATE ui db curriculum simcore Qt6::Widgets)
    target_compile_definitions(microsim PRIVATE MICROSIM_VERSION_STRING="${PROJECT_VERSION}")
    microsim_target_defaults(microsim)
    microsim_attach_translations(microsim)
endif()
