# Benchmark code behind `microsim-cli bench`. The only place where the peer
# engines (Bullet, FCL) are linked: never into simcore or the GUI.
# An OBJECT library so that every benchmark's static registration is linked in.
add_library(microsim_bench OBJECT bench_registry.cpp bench_registry.h)
target_include_directories(microsim_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(microsim_bench PUBLIC simcore curriculum Qt6::Core)
microsim_target_defaults(microsim_bench)

# One include per benchmark family (tissue, suture, collision, runtime, ...): each
# adds its sources and peer libraries with target_sources/target_link_libraries.
file(GLOB _bench_families CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f IN LISTS _bench_families)
    include(${f})
endforeach()
