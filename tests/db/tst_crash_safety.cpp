// Crash safety: a child recording an attempt is killed with SIGKILL. The file
// passes integrity_check, holds every event handed in more than a second before
// the kill (gapless, in order), and the attempt reads `interrupted` once its
// heartbeat is stale, while a fresh heartbeat is left alone.
#include "db_test_util.h"

#include <db/attempt_repository.h>
#include <db/maintenance.h>

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <algorithm>

using namespace db;

class TstCrashSafety : public QObject {
    Q_OBJECT
private slots:
    void killedWriterLosesNothingCommitted_data();
    void killedWriterLosesNothingCommitted();
};

void TstCrashSafety::killedWriterLosesNothingCommitted_data()
{
    QTest::addColumn<int>("runMs");
    QTest::newRow("after 1.5 s") << 1500;
    QTest::newRow("after 3 s") << 3000;
}

void TstCrashSafety::killedWriterLosesNothingCommitted()
{
    QFETCH(int, runMs);
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("crash.sqlite"));
    const User trainee = dbtest::populatedCopy(path).trainee;
    QProcess child;
    child.setProgram(QStringLiteral(MICROSIM_BIN_DIR "/db_crash_writer"));
    child.setArguments({path, QString::number(trainee.id)});
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start();
    QVERIFY(child.waitForStarted());

    QElapsedTimer clock;
    std::vector<qint64> seenAt;  // seenAt[i]: when "appended i" was read, ms on `clock`
    qint64 attemptId = 0;
    QByteArray buffer;
    bool started = false;
    // Runs at least runMs, and until >100 events are older than a second (a
    // loaded machine hands in fewer per second).
    const auto enoughOldEvents = [&] {
        return std::count_if(seenAt.begin(), seenAt.end(), [&](qint64 t) { return t < clock.elapsed() - 1000; }) > 100;
    };
    while (!started || clock.elapsed() < runMs || !enoughOldEvents()) {
        QVERIFY2(!started || clock.elapsed() < 60000, "the writer is far too slow");
        QVERIFY2(child.state() == QProcess::Running, "the writer died on its own");
        child.waitForReadyRead(50);
        buffer += child.readAllStandardOutput();
        qsizetype nl;
        while ((nl = buffer.indexOf('\n')) >= 0) {
            const QByteArray line = buffer.left(nl);
            buffer.remove(0, nl + 1);
            if (line.startsWith("attempt ")) {
                attemptId = line.mid(8).toLongLong();
                clock.start();
                started = true;
            } else if (line.startsWith("appended ")) {
                QCOMPARE(line.mid(9).toLongLong(), qint64(seenAt.size()));
                seenAt.push_back(clock.elapsed());
            }
        }
    }
    child.kill();  // SIGKILL: no destructor, no final commit
    const qint64 killedAt = clock.elapsed();
    QVERIFY(child.waitForFinished(10000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    QVERIFY(attemptId > 0);
    // Events handed in at least 1 s before the kill must be committed.
    qint64 mustHave = -1;
    for (std::size_t i = 0; i < seenAt.size(); ++i)
        if (seenAt[i] < killedAt - 1000) mustHave = qint64(i);
    QVERIFY2(mustHave > 100, "the writer handed in too few events to test anything");

    {
        // Straight after the crash the heartbeat is fresh: not yet interrupted.
        Database d(path);  // runs integrity_check (throws IntegrityError) and the sweep
        QVERIFY(d.integrityProblems().isEmpty());
        const auto a = AttemptRepository(d).get(trainee, attemptId);
        QCOMPARE(a->state, AttemptState::Running);
    }
    QTest::qWait(1200);
    OpenOptions o;
    o.staleAfter = std::chrono::milliseconds(1000);  // "a few seconds" in production (5 s), shortened here
    Database d(path, o);
    QCOMPARE(d.sweptAtOpen(), 1);
    AttemptRepository att(d);
    const auto a = att.get(trainee, attemptId);
    QCOMPARE(a->state, AttemptState::Interrupted);
    QCOMPARE(a->endedAt, a->heartbeatAt);
    const auto events = att.events(trainee, attemptId);
    QVERIFY2(qint64(events.size()) > mustHave,
             qPrintable(QStringLiteral("%1 events stored, %2 were handed in >1 s before the kill").arg(events.size()).arg(mustHave + 1)));
    QVERIFY(events.size() <= seenAt.size() + 1);  // nothing invented (one may be handed in but not yet printed)
    for (std::size_t i = 0; i < events.size(); ++i) {
        QCOMPARE(events[i].seq, qint64(i));
        QCOMPARE(QJsonDocument::fromJson(events[i].payload.toUtf8()).object().value(QLatin1String("i")).toInteger(), qint64(i));
    }
    // Recording chunks committed with them, in order.
    const auto chunks = att.recordingChunks(trainee, attemptId);
    QVERIFY(chunks.size() >= std::size_t(mustHave / 25));
    for (std::size_t i = 0; i < chunks.size(); ++i) QCOMPARE(chunks[i].seq, qint64(i));
    QVERIFY(checkDatabase(d).ok());
    qInfo("%zu events stored, %lld handed in >1 s before the kill, %zu printed", events.size(), mustHave + 1, seenAt.size());
}

QTEST_GUILESS_MAIN(TstCrashSafety)
#include "tst_crash_safety.moc"
