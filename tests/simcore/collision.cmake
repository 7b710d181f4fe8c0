# collision: sphere trees, queries against brute force, swept needle edges, the world.
microsim_add_test(tst_primitive_distance SOURCES tst_primitive_distance.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_swept_segment_triangle SOURCES tst_swept_segment_triangle.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_sphere_tree SOURCES tst_sphere_tree.cpp collision_fixtures.h LIBS simcore LABEL simcore)
microsim_add_test(tst_collision_queries SOURCES tst_collision_queries.cpp collision_fixtures.h LIBS simcore LABEL simcore)
microsim_add_test(tst_collision_world SOURCES tst_collision_world.cpp collision_fixtures.h LIBS simcore LABEL simcore)
