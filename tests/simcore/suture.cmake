# simcore/suture tests
microsim_add_test(tst_suture_chain SOURCES tst_suture_chain.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_suture_constraints SOURCES tst_suture_constraints.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_knot SOURCES tst_knot.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_suture_gravity SOURCES tst_suture_gravity.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_suture_tissue SOURCES tst_suture_tissue.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_suture_knot_schedule SOURCES tst_suture_knot_schedule.cpp LIBS simcore LABEL simcore)
# The projection is internal to simcore (simcore/src/suture): its regimes are tested directly.
microsim_add_test(tst_chain_projection SOURCES tst_chain_projection.cpp LIBS simcore LABEL simcore)
target_include_directories(tst_chain_projection PRIVATE ${PROJECT_SOURCE_DIR}/simcore/src)
microsim_add_test(tst_knot_motion SOURCES tst_knot_motion.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_knot_hand_tie SOURCES tst_knot_hand_tie.cpp LIBS simcore LABEL simcore)
