microsim_add_test(tst_tools SOURCES tst_tools.cpp LIBS simcore LABEL simcore)
