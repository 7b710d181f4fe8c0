// The recording writer thread and the UI thread at the same time, each on its
// own connection: no "database is locked" (or any other) failure on either side.
#include "db_test_util.h"

#include <db/attempt_recorder.h>
#include <db/attempt_repository.h>
#include <db/settings_repository.h>

#include <QElapsedTimer>
#include <QtTest>

#include <atomic>
#include <thread>

using namespace db;

class TstConcurrency : public QObject {
    Q_OBJECT
private slots:
    void writerAndReadersTogether();
};

void TstConcurrency::writerAndReadersTogether()
{
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("c.sqlite"));
    Database ui(path);
    const auto p = dbtest::populate(ui);

    AttemptStart s;
    s.userId = p.trainee.id;
    s.sceneName = QStringLiteral("two-vessels");
    std::atomic<bool> stop{false};
    std::atomic<qint64> handedIn{0};
    QStringList writerErrors;
    std::unique_ptr<AttemptRecorder> rec = std::make_unique<AttemptRecorder>(path, p.trainee, s, RecorderOptions{std::chrono::milliseconds(50)});
    const qint64 attemptId = rec->attemptId();
    // The simulation: ~1000 events/s and a 4 KiB recording chunk every 10 events,
    // several times what a real run hands in.
    std::thread sim([&] {
        qint64 i = 0;
        while (!stop.load()) {
            rec->addEvent(0.001 * double(i), QStringLiteral("step"), QStringLiteral("{\"i\":%1}").arg(i));
            if (i % 10 == 0) rec->addRecordingChunk(0.0, 0.0, QStringLiteral("test/1"), QByteArray(4096, char(i)));
            ++i;
            handedIn.store(i);
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    // A second recorder on the same file (another program), committing at 50 Hz.
    std::thread other([&] {
        try {
            OpenOptions o;
            o.checkIntegrity = false;
            Database d(path, o);
            AttemptRepository att(d);
            AttemptStart s2;
            s2.userId = p.otherTrainee.id;
            s2.sceneName = QStringLiteral("two-vessels");
            const qint64 id = att.start(p.otherTrainee, s2);
            while (!stop.load()) {
                AttemptBatch b;
                b.events.push_back(EventRecord{0, 0.0, QStringLiteral("poke"), QStringLiteral("{}")});
                att.append(p.otherTrainee, id, b);
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            att.finish(p.otherTrainee, id, AttemptResult{});
        } catch (const DbError& e) {
            writerErrors << e.message();
        }
    });

    // The UI: dashboards reading, and small writes (settings) in between.
    QStringList uiErrors;
    AttemptRepository att(ui);
    SettingsRepository settings(ui);
    int reads = 0, writes = 0;
    qint64 lastSeen = 0;
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 3000) {
        try {
            const auto list = att.list(p.supervisor);
            QVERIFY(!list.empty());
            const auto mine = att.get(p.trainee, attemptId);
            QVERIFY(mine->eventCount >= lastSeen);  // grows, never goes back
            lastSeen = mine->eventCount;
            if (reads % 10 == 0) QVERIFY(att.events(p.admin, attemptId).size() >= std::size_t(lastSeen));
            ++reads;
            if (reads % 5 == 0) {
                settings.setValue(p.admin, QStringLiteral("ui.last_dashboard"), QString::number(reads));
                ++writes;
            }
        } catch (const DbError& e) {
            uiErrors << e.message();
        }
    }
    stop.store(true);
    sim.join();
    other.join();
    rec->finish(AttemptResult{});
    QVERIFY2(rec->lastError().isEmpty(), qPrintable(rec->lastError()));
    rec.reset();
    QVERIFY2(uiErrors.isEmpty(), qPrintable(uiErrors.join(QLatin1Char('\n'))));
    QVERIFY2(writerErrors.isEmpty(), qPrintable(writerErrors.join(QLatin1Char('\n'))));
    const auto a = att.get(p.trainee, attemptId);
    QCOMPARE(a->state, AttemptState::Completed);
    QCOMPARE(qint64(a->eventCount), handedIn.load());
    QVERIFY(lastSeen > 0);
    QVERIFY(writes > 0);
    qInfo("%d UI reads, %d UI writes, %lld events recorded meanwhile, 0 lock failures", reads, writes, handedIn.load());
}

QTEST_GUILESS_MAIN(TstConcurrency)
#include "tst_concurrency.moc"
