#include <QtTest>
class TstTissueForces : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(TstTissueForces)
#include "tst_tissue_forces.moc"
