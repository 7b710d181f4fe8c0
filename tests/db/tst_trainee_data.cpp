// Data protection: a trainee's complete export, and deletion by an admin that
// leaves no personal data behind (not in the tables, the audit log or free pages).
#include "db_test_util.h"

#include <db/attempt_repository.h>
#include <db/audit_log.h>
#include <db/trainee_data.h>

#include <QJsonArray>
#include <QtTest>

using namespace db;

class TstTraineeData : public QObject {
    Q_OBJECT
private slots:
    void exportHoldsEverything();
    void deletionLeavesNoPersonalData();
    void onlyTraineesAreDeleted();
};

static qint64 recordAttempt(Database& d, const User& u, const QString& marker)
{
    AttemptRepository att(d);
    AttemptStart s;
    s.userId = u.id;
    s.sceneName = QStringLiteral("two-vessels");
    const qint64 id = att.start(u, s);
    AttemptBatch b;
    b.events.push_back(EventRecord{0, 0.5, QStringLiteral("grasp"), QStringLiteral("{\"note\":\"%1\"}").arg(marker)});
    b.events.push_back(EventRecord{0, 1.5, QStringLiteral("release"), QStringLiteral("{}")});
    b.metrics.push_back(MetricRecord{QStringLiteral("time"), 42.0, QStringLiteral("s")});
    b.chunks.push_back(RecordingChunk{0, 0.0, 1.5, QStringLiteral("test/1"), marker.toUtf8()});
    AttemptResult r;
    r.score = 66.0;
    att.finish(u, id, r, b);
    return id;
}

void TstTraineeData::exportHoldsEverything()
{
    QTemporaryDir tmp;
    const auto p = dbtest::populatedCopy(tmp.filePath(QStringLiteral("e.sqlite")));
    Database d(tmp.filePath(QStringLiteral("e.sqlite")));
    recordAttempt(d, p.trainee, QStringLiteral("first"));
    recordAttempt(d, p.trainee, QStringLiteral("second"));
    recordAttempt(d, p.otherTrainee, QStringLiteral("not-hers"));
    const QJsonObject doc = exportTraineeData(d, p.trainee, p.trainee.id);
    QCOMPARE(doc.value(QLatin1String("format_version")).toInt(), 1);
    QCOMPARE(doc.value(QLatin1String("user")).toObject().value(QLatin1String("name")).toString(), QStringLiteral("tina"));
    QCOMPARE(doc.value(QLatin1String("user")).toObject().value(QLatin1String("cohorts")).toArray().first().toString(), QStringLiteral("A"));
    const QJsonArray attempts = doc.value(QLatin1String("attempts")).toArray();
    QCOMPARE(attempts.size(), 2);
    const QJsonObject a = attempts.first().toObject();
    QCOMPARE(a.value(QLatin1String("events")).toArray().size(), 2);
    QCOMPARE(a.value(QLatin1String("metrics")).toArray().first().toObject().value(QLatin1String("unit")).toString(), QStringLiteral("s"));
    QCOMPARE(QByteArray::fromBase64(a.value(QLatin1String("recording_chunks")).toArray().first().toObject().value(QLatin1String("data_base64")).toString().toLatin1()),
             QByteArray("first"));
    QCOMPARE(a.value(QLatin1String("score")).toDouble(), 66.0);
    QVERIFY(!QJsonDocument(doc).toJson().contains("not-hers"));
    // Audited, and refused to a supervisor of another cohort.
    QCOMPARE(listAudit(d, p.admin).back().action, QStringLiteral("trainee.export"));
    QVERIFY_THROWS_EXCEPTION(AccessDenied, exportTraineeData(d, p.otherSupervisor, p.trainee.id));
    QVERIFY_THROWS_EXCEPTION(AccessDenied, exportTraineeData(d, p.otherTrainee, p.trainee.id));
}

void TstTraineeData::deletionLeavesNoPersonalData()
{
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("d.sqlite"));
    const dbtest::Population p = dbtest::populatedCopy(path);
    {
        Database d(path);
        recordAttempt(d, p.trainee, QStringLiteral("Tina-Marker-Event"));
        recordAttempt(d, p.otherTrainee, QStringLiteral("Otto-Marker-Event"));
        d.query(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
        QVERIFY(dbtest::readWithSidecars(path).contains("Tina Trainee"));
        QVERIFY(dbtest::readWithSidecars(path).contains("Tina-Marker-Event"));
        const DeletionReport r = deleteTraineeData(d, p.admin, p.trainee.id);
        QCOMPARE(r.attempts, 1);
        QCOMPARE(r.events, 2);
        QCOMPARE(r.metrics, 1);
        QCOMPARE(r.recordingChunks, 1);
        QVERIFY(!AccountRepository(d).userById(p.admin, p.trainee.id));
        QCOMPARE(int(AttemptRepository(d).list(p.admin).size()), 1);  // Otto's stays
        const AuditEntry last = listAudit(d, p.admin).back();
        QCOMPARE(last.action, QStringLiteral("trainee.delete"));
        QCOMPARE(last.object, QStringLiteral("user:%1").arg(p.trainee.id));
        QVERIFY(verifyAuditChain(d).ok());
        QVERIFY(d.integrityProblems().isEmpty());
        d.query(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
    }
    // Not in any table, not in the audit log, not in free pages of the file.
    const QByteArray bytes = dbtest::readWithSidecars(path);
    for (const char* s : {"Tina Trainee", "Tina-Marker-Event", "tina-pass"}) QVERIFY2(!bytes.contains(s), s);
    QVERIFY(bytes.contains("Otto-Marker-Event"));
}

void TstTraineeData::onlyTraineesAreDeleted()
{
    QTemporaryDir tmp;
    const auto p = dbtest::populatedCopy(tmp.filePath(QStringLiteral("o.sqlite")));
    Database d(tmp.filePath(QStringLiteral("o.sqlite")));
    QVERIFY_THROWS_EXCEPTION(DbError, deleteTraineeData(d, p.admin, p.supervisor.id));
    QVERIFY_THROWS_EXCEPTION(AccessDenied, deleteTraineeData(d, p.supervisor, p.trainee.id));
    QVERIFY(AccountRepository(d).userById(p.admin, p.trainee.id).has_value());
}

QTEST_GUILESS_MAIN(TstTraineeData)
#include "tst_trainee_data.moc"
