#include <QtTest>
class TstTissueQuasiStatic : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(TstTissueQuasiStatic)
#include "tst_tissue_quasi_static.moc"
