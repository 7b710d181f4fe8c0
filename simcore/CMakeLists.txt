# simcore: the physics library. No Qt, no database, no screen.
# Public headers live in include/simcore/<concept>/, private code in src/<concept>/.
file(GLOB_RECURSE SIMCORE_SOURCES CONFIGURE_DEPENDS src/*.cpp src/*.h)
file(GLOB_RECURSE SIMCORE_PUBLIC_HEADERS CONFIGURE_DEPENDS include/simcore/*.h)

add_library(simcore STATIC ${SIMCORE_SOURCES} ${SIMCORE_PUBLIC_HEADERS})
add_library(microsim::simcore ALIAS simcore)
target_include_directories(simcore
    PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(simcore PUBLIC Eigen3::Eigen Threads::Threads PRIVATE microsim::openigtlink)
target_compile_definitions(simcore PUBLIC
    SIMCORE_VERSION_STRING="${PROJECT_VERSION}"
    EIGEN_MPL2_ONLY)
microsim_target_defaults(simcore)

# Guard the dependency direction: simcore must never link Qt, directly or through
# another target. Checked at configure time on the whole link closure.
function(_simcore_check_no_qt target depth)
    if(depth GREATER 8)
        return()
    endif()
    get_target_property(_libs ${target} LINK_LIBRARIES)
    get_target_property(_ilibs ${target} INTERFACE_LINK_LIBRARIES)
    foreach(lib IN LISTS _libs _ilibs)
        if(lib MATCHES "^Qt[0-9]*::|Qt6|Qt5")
            message(FATAL_ERROR "simcore must not depend on Qt, but ${target} links ${lib}")
        endif()
        if(TARGET ${lib})
            math(EXPR _next "${depth} + 1")
            _simcore_check_no_qt(${lib} ${_next})
        endif()
    endforeach()
endfunction()
cmake_language(DEFER CALL _simcore_check_no_qt simcore 0)
