// The API a run records through: AttemptRecorder on its own thread and
// connection, over AttemptRepository.
#include "db_test_util.h"

#include <db/attempt_recorder.h>
#include <db/attempt_repository.h>
#include <db/lesson_repository.h>

#include <QtTest>

using namespace db;

class TstAttemptRecorder : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void recordsALessonAttempt();
    void freePracticeNamesTheScene();
    void unfinishedRecorderAborts();
    void heartbeatMovesWithoutEvents();
    void refusesAnotherUsersAttempt();
    void refusesChangedLessonWithoutVersionBump();
    void keepsDataWhenTheAttemptWasSwept();

private:
    AttemptStart lessonStart() const;
    std::unique_ptr<QTemporaryDir> tmp_;
    QString path_;
    std::unique_ptr<Database> db_;
    dbtest::Population p_;
};

void TstAttemptRecorder::init()
{
    tmp_ = std::make_unique<QTemporaryDir>();
    path_ = tmp_->filePath(QStringLiteral("r.sqlite"));
    p_ = dbtest::populatedCopy(path_);
    db_ = std::make_unique<Database>(path_);
}

void TstAttemptRecorder::cleanup()
{
    db_.reset();
    tmp_.reset();
}

AttemptStart TstAttemptRecorder::lessonStart() const
{
    AttemptStart s;
    s.userId = p_.trainee.id;
    s.lessonId = QStringLiteral("handling-basics");
    s.lessonVersion = 2;
    s.lessonContentHash = QStringLiteral("aa11");
    s.lessonTitle = QStringLiteral("Handling basics");
    s.sceneName = QStringLiteral("two-vessels");
    s.sceneHash = QStringLiteral("bb22");
    s.programVersion = QStringLiteral("0.1.0");
    s.simcoreVersion = QStringLiteral("0.1.0");
    return s;
}

void TstAttemptRecorder::recordsALessonAttempt()
{
    LessonRepository(*db_).setThreshold(p_.admin, QStringLiteral("handling-basics"), 70.0, QStringLiteral("rubric"), QStringLiteral("initial"));
    qint64 id = 0;
    {
        AttemptRecorder rec(path_, p_.trainee, lessonStart());
        id = rec.attemptId();
        QCOMPARE(AttemptRepository(*db_).get(p_.trainee, id)->state, AttemptState::Running);
        for (int i = 0; i < 500; ++i) rec.addEvent(0.01 * i, QStringLiteral("step"), QStringLiteral("{\"i\":%1}").arg(i));
        rec.addMetric(QStringLiteral("time"), 84.25, QStringLiteral("s"));
        rec.addMetric(QStringLiteral("bite_size"), 0.31, QStringLiteral("mm"));
        rec.addRecordingChunk(0.0, 4.99, QStringLiteral("test/1"), QByteArray(4096, 'x'));
        rec.flush();
        QCOMPARE(rec.committedEvents(), qint64(500));
        QCOMPARE(AttemptRepository(*db_).get(p_.trainee, id)->eventCount, 500);
        rec.addEvent(5.0, QStringLiteral("knot"));
        AttemptResult r;
        r.score = 80.0;
        rec.finish(r);
        QVERIFY_THROWS_EXCEPTION(DbError, rec.addEvent(6.0, QStringLiteral("late")));
        QVERIFY_THROWS_EXCEPTION(DbError, rec.finish(r));
    }
    const auto a = AttemptRepository(*db_).get(p_.trainee, id);
    QCOMPARE(a->state, AttemptState::Completed);
    QCOMPARE(a->eventCount, 501);
    QCOMPARE(*a->score, 80.0);
    QCOMPARE(*a->passed, true);  // judged against the threshold in force at the start
    QCOMPARE(*a->thresholdMinScore, 70.0);
    QCOMPARE(a->thresholdVersion, 1);
    QCOMPARE(a->lessonId, QStringLiteral("handling-basics"));
    QCOMPARE(a->lessonVersion, 2);
    QCOMPARE(a->lessonContentHash, QStringLiteral("aa11"));
    QCOMPARE(a->programVersion, QStringLiteral("0.1.0"));
    QVERIFY(!a->endedAt.isEmpty());
    QVERIFY(a->endedAt >= a->startedAt);
    const auto m = AttemptRepository(*db_).metrics(p_.trainee, id);
    QCOMPARE(int(m.size()), 2);
    QCOMPARE(m[1].unit, QStringLiteral("mm"));
    QCOMPARE(AttemptRepository(*db_).recordingChunks(p_.trainee, id).front().data, QByteArray(4096, 'x'));
    // A later threshold change does not rewrite the verdict of an earlier attempt.
    LessonRepository(*db_).setThreshold(p_.admin, QStringLiteral("handling-basics"), 90.0, QStringLiteral("rubric"), QStringLiteral("harder"));
    QCOMPARE(*AttemptRepository(*db_).get(p_.trainee, id)->thresholdMinScore, 70.0);
}

void TstAttemptRecorder::freePracticeNamesTheScene()
{
    AttemptStart s;
    s.userId = p_.trainee.id;
    s.sceneName = QStringLiteral("two-vessels");
    s.sceneHash = QStringLiteral("cc33");
    AttemptRecorder rec(path_, p_.trainee, s);
    rec.finish(AttemptResult{});
    const auto a = AttemptRepository(*db_).get(p_.trainee, rec.attemptId());
    QVERIFY(a->lessonId.isEmpty());
    QCOMPARE(a->sceneName, QStringLiteral("two-vessels"));
    QVERIFY(!a->passed.has_value());
    AttemptStart none;
    none.userId = p_.trainee.id;
    QVERIFY_THROWS_EXCEPTION(DbError, AttemptRecorder(path_, p_.trainee, none));
}

void TstAttemptRecorder::unfinishedRecorderAborts()
{
    qint64 id = 0;
    {
        AttemptRecorder rec(path_, p_.trainee, lessonStart());
        id = rec.attemptId();
        rec.addEvent(0.5, QStringLiteral("grasp"));
    }
    const auto a = AttemptRepository(*db_).get(p_.trainee, id);
    QCOMPARE(a->state, AttemptState::Aborted);
    QVERIFY(!a->valid);
    QCOMPARE(a->eventCount, 1);  // what was handed in is kept
    QVERIFY(!a->invalidReasons.isEmpty());
}

void TstAttemptRecorder::heartbeatMovesWithoutEvents()
{
    AttemptRecorder rec(path_, p_.trainee, lessonStart());
    const QString first = AttemptRepository(*db_).get(p_.trainee, rec.attemptId())->heartbeatAt;
    QTest::qWait(20);
    rec.flush();
    const QString later = AttemptRepository(*db_).get(p_.trainee, rec.attemptId())->heartbeatAt;
    QVERIFY2(later > first, qPrintable(first + QLatin1String(" -> ") + later));
    QVERIFY(rec.commits() >= 1);
}

void TstAttemptRecorder::refusesAnotherUsersAttempt()
{
    QVERIFY_THROWS_EXCEPTION(AccessDenied, AttemptRecorder(path_, p_.otherTrainee, lessonStart()));
    QVERIFY_THROWS_EXCEPTION(AccessDenied, AttemptRecorder(path_, p_.supervisor, lessonStart()));
    AttemptRecorder byAdmin(path_, p_.admin, lessonStart());  // the CLI's `run --user NAME` acts so
    byAdmin.finish(AttemptResult{});
    QCOMPARE(AttemptRepository(*db_).get(p_.trainee, byAdmin.attemptId())->userId, p_.trainee.id);
}

void TstAttemptRecorder::refusesChangedLessonWithoutVersionBump()
{
    {
        AttemptRecorder rec(path_, p_.trainee, lessonStart());
        rec.finish(AttemptResult{});
    }
    AttemptStart changed = lessonStart();
    changed.lessonContentHash = QStringLiteral("ffff");
    try {
        AttemptRecorder rec(path_, p_.trainee, changed);
        QFAIL("a changed lesson with the same version was accepted");
    } catch (const DbError& e) {
        QVERIFY2(e.message().contains(QLatin1String("without a version bump")), qPrintable(e.message()));
    }
}

void TstAttemptRecorder::keepsDataWhenTheAttemptWasSwept()
{
    AttemptRecorder rec(path_, p_.trainee, lessonStart());
    rec.addEvent(0.1, QStringLiteral("grasp"));
    rec.flush();
    // As if the machine slept for a minute: another program's sweep marks it interrupted.
    db_->query(QStringLiteral("UPDATE attempts SET heartbeat_at = '2000-01-01T00:00:00.000Z' WHERE id = ?"), {rec.attemptId()});
    QCOMPARE(sweepInterruptedAttempts(*db_), 1);
    rec.addEvent(0.2, QStringLiteral("poke"));
    QVERIFY_THROWS_EXCEPTION(DbError, rec.flush());
    QVERIFY(rec.lastError().contains(QLatin1String("no longer running")));
    const auto a = AttemptRepository(*db_).get(p_.trainee, rec.attemptId());
    QCOMPARE(a->state, AttemptState::Interrupted);
    QCOMPARE(a->eventCount, 1);
}

QTEST_GUILESS_MAIN(TstAttemptRecorder)
#include "tst_attempt_recorder.moc"
