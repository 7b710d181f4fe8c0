#include <QtTest>
class TstTissueIntegrators : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(TstTissueIntegrators)
#include "tst_tissue_integrators.moc"
