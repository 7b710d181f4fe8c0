# Tissue: force model, integrators, quasi-static solvers, vessel stiffness.
microsim_add_test(tst_tissue_forces SOURCES tst_tissue_forces.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_tissue_vessel_stiffness SOURCES tst_tissue_vessel_stiffness.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_tissue_integrators SOURCES tst_tissue_integrators.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_tissue_quasi_static SOURCES tst_tissue_quasi_static.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_tissue_external_force SOURCES tst_tissue_external_force.cpp LIBS simcore LABEL simcore)
microsim_add_test(tst_tissue_multigrid SOURCES tst_tissue_multigrid.cpp LIBS simcore LABEL simcore)
