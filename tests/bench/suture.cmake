# `microsim-cli bench suture`: the suture step (follow-the-leader alone and the full anastomosis step).
target_sources(microsim_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/bench_suture.cpp)
