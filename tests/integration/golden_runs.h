#pragma once
// The golden runs: recorded once, kept in tests/data/golden with their
// metrics, replayed by every test run. A change to the physics that changes a
// score makes tst_golden fail, so it is seen and made deliberately: rerun
//   MICROSIM_UPDATE_GOLDEN=1 build/ci/bin/tst_golden
// and commit the new recordings and metrics with the reason.
#include <QString>
#include <QStringList>

struct GoldenRun {
    QString name;      // file base name in tests/data/golden
    QStringList args;  // `microsim-cli run` arguments that make it (without --record/--json)
};

inline QList<GoldenRun> goldenRuns()
{
    const QString scripts = QStringLiteral(MICROSIM_SOURCE_DIR "/tests/data/scripts/");
    return {
        {QStringLiteral("vessel-handling-grasp-lift"),
         {"--scene", "vessel-handling", "--autopilot", "grasp-lift"}},
        {QStringLiteral("vessel-handling-grasp-lift-jitter-3"),
         {"--scene", "vessel-handling", "--autopilot", "grasp-lift", "--jitter", "3"}},
        {QStringLiteral("vessel-handling-grab-lift-poke"),
         {"--scene", "vessel-handling", "--script", scripts + "grab-lift-poke.json", "--seconds", "4"}},
    };
}
