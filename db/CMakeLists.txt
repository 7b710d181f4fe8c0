# db: schema, migrations, repositories and access control (QtSql). Knows nothing
# of simcore internals; stores plain records.
set(CMAKE_AUTOMOC ON)
file(GLOB DB_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(db STATIC ${DB_SOURCES})
target_include_directories(db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(db PUBLIC Qt6::Core Qt6::Sql PRIVATE PkgConfig::SODIUM)
microsim_target_defaults(db)
