target_sources(microsim_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/bench_runtime.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_runtime_scenes.cpp ${CMAKE_CURRENT_LIST_DIR}/bench_runtime_scenes.h)
