// KnotSchedule: recognition is due after motion past the threshold, after a
// change of node count, and at the latest after the interval; not otherwise.
#include <simcore/suture/knot_schedule.h>

#include <QtTest>

#include <vector>

using namespace simcore;

class TstSutureKnotSchedule : public QObject {
    Q_OBJECT
private slots:
    void dueOnMotionCountAndInterval();
};

void TstSutureKnotSchedule::dueOnMotionCountAndInterval()
{
    KnotSchedule sch(0.025, 10);
    std::vector<Vec3> x(50);
    for (int i = 0; i < 50; ++i) x[i] = Vec3(0.1 * i, 0, 0);
    QVERIFY(sch.due(x));   // first call
    QVERIFY(!sch.due(x));  // nothing moved
    // Creeping motion: each step well under the threshold; due once the
    // accumulated motion since the last recognition passes it, not before.
    int dueAt = -1;
    for (int k = 1; k <= 9 && dueAt < 0; ++k) {
        x[20].z() += 0.01;
        if (sch.due(x)) dueAt = k;
    }
    QCOMPARE(dueAt, 3);  // 0.03 mm > 0.025 mm; 0.02 mm was not
    // Lying still: due after the interval anyway (10 calls after the last run).
    int calls = 0;
    while (!sch.due(x)) ++calls;
    QCOMPARE(calls, 9);
    // A break changes the node count.
    x.pop_back();
    QVERIFY(sch.due(x));
    QVERIFY(!sch.due(x));
    sch.reset();
    QVERIFY(sch.due(x));
}

QTEST_GUILESS_MAIN(TstSutureKnotSchedule)
#include "tst_suture_knot_schedule.moc"
