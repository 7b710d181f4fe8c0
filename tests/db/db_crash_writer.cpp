// Helper for tst_crash_safety: records an attempt for user ID into DBPATH,
// handing in one event every 2 ms (and a recording chunk every 25 events), and
// prints "appended N" after handing in event N, until it is killed.
#include <db/attempt_recorder.h>

#include <QCoreApplication>

#include <chrono>
#include <cstdio>
#include <thread>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc != 3) {
        std::fprintf(stderr, "usage: db_crash_writer DBPATH USER_ID\n");
        return 2;
    }
    db::User user;
    user.id = QByteArray(argv[2]).toLongLong();
    db::AttemptStart start;
    start.userId = user.id;
    start.sceneName = QStringLiteral("two-vessels");
    start.sceneHash = QStringLiteral("0123abcd");
    start.programVersion = QStringLiteral("test");
    start.simcoreVersion = QStringLiteral("test");
    try {
        db::AttemptRecorder rec(QString::fromLocal8Bit(argv[1]), user, start);
        std::printf("attempt %lld\n", static_cast<long long>(rec.attemptId()));
        std::fflush(stdout);
        for (long long i = 0;; ++i) {
            rec.addEvent(0.002 * double(i), QStringLiteral("tick"), QStringLiteral("{\"i\":%1}").arg(i));
            if (i % 25 == 24) rec.addRecordingChunk(0.002 * double(i - 24), 0.002 * double(i), QStringLiteral("test/1"), QByteArray(512, char(i)));
            std::printf("appended %lld\n", i);
            std::fflush(stdout);
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    } catch (const db::DbError& e) {
        std::fprintf(stderr, "db_crash_writer: %s\n", e.what());
        return 1;
    }
}
