cmake_minimum_required(VERSION 3.25)
project(MicroSim VERSION 0.1.0 DESCRIPTION "Microvascular anastomosis simulator" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(MICROSIM_BUILD_GUI "Build the Qt Widgets/Qt3D shell (ui/ and the microsim executable)" ON)
option(MICROSIM_BUILD_BENCH "Build the benchmark code behind 'microsim-cli bench' (Bullet, FCL peers)" ON)

if(CMAKE_PROJECT_NAME STREQUAL PROJECT_NAME)
    set(MICROSIM_TOP_LEVEL ON)
else()
    set(MICROSIM_TOP_LEVEL OFF)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

include(microsim_compile_options)
include(microsim_translations)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Sql Test LinguistTools)
if(MICROSIM_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts 3DCore 3DRender 3DExtras 3DInput 3DLogic)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(OpenIGTLink REQUIRED CONFIG PATHS /usr/lib/openigtlink)
if(NOT TARGET microsim::openigtlink)
    # Debian's OpenIGTLinkConfig.cmake sets variables only; wrap them in a target.
    find_library(MICROSIM_IGTL_LIBRARY NAMES OpenIGTLink HINTS ${OpenIGTLink_LIBRARY_DIRS} REQUIRED)
    add_library(microsim::openigtlink UNKNOWN IMPORTED)
    set_target_properties(microsim::openigtlink PROPERTIES
        IMPORTED_LOCATION "${MICROSIM_IGTL_LIBRARY}"
        INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}")
endif()

add_subdirectory(simcore)
add_subdirectory(curriculum)
add_subdirectory(db)
if(MICROSIM_BUILD_GUI)
    add_subdirectory(ui)
endif()
if(MICROSIM_TOP_LEVEL AND MICROSIM_BUILD_BENCH)
    add_subdirectory(tests/bench)
endif()
add_subdirectory(app)
add_subdirectory(translations)

if(MICROSIM_TOP_LEVEL)
    include(CTest)
    include(microsim_testing)
    if(BUILD_TESTING)
        add_subdirectory(tests)
    endif()
endif()
