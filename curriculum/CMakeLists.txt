# curriculum: lessons, scenes, rubrics, progression (QtCore only). Parses the
# shipped JSON into simcore definitions; no database, no widgets.
set(CMAKE_AUTOMOC ON)
file(GLOB CURRICULUM_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(curriculum STATIC ${CURRICULUM_SOURCES})
target_include_directories(curriculum PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(curriculum PUBLIC simcore Qt6::Core)
microsim_target_defaults(curriculum)

# Shipped data is compiled in as Qt resources, so the built binaries find it
# without an install step: :/curriculum/lessons/*.json, :/curriculum/scenes/*.json, ...
file(GLOB CURRICULUM_DATA RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     lessons/*.json scenes/*.json autopilot/*.json)
qt_add_resources(curriculum curriculum_data PREFIX /curriculum FILES ${CURRICULUM_DATA})
