# collision benchmark: microsim sphere trees side by side with FCL 0.7 and brute force.
find_package(fcl 0.7 REQUIRED CONFIG)
target_sources(microsim_bench PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision_engine.h
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision_scene.h
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision_scene.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision_recorded.h
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision_recorded.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision_microsim.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_collision_fcl.cpp)
target_link_libraries(microsim_bench PRIVATE fcl)
