# Tissue benchmark (issue 3): `microsim-cli bench tissue`.
target_sources(microsim_bench PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_scenario.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_scenario.h
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_plot.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_tissue_plot.h)
