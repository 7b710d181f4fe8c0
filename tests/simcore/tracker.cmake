microsim_add_test(tst_tracker_processing SOURCES tst_tracker_processing.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_tracker_sources SOURCES tst_tracker_sources.cpp LIBS simcore LABEL simcore)
# The test runs its own OpenIGTLink server, so it links the library itself.
microsim_add_test(tst_igtl_source SOURCES tst_igtl_source.cpp LIBS simcore microsim::openigtlink LABEL simcore TIMEOUT 120)
