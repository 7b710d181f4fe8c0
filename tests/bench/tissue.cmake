# Tissue benchmark (issue 3): `microsim-cli bench tissue`.
target_sources(microsim_bench PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_scenario.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_scenario.h
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_plot.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_plot.h)

# Peer row: Bullet's soft body on the same mesh, when libbullet-dev is installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MICROSIM_TISSUE_BULLET IMPORTED_TARGET bullet)
if(MICROSIM_TISSUE_BULLET_FOUND)
    target_sources(microsim_bench PRIVATE
        ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_bullet.cpp
        ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_bullet.h)
    target_link_libraries(microsim_bench PRIVATE PkgConfig::MICROSIM_TISSUE_BULLET)
    set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/bench_tissue.cpp PROPERTIES COMPILE_DEFINITIONS MICROSIM_HAVE_BULLET)
endif()
