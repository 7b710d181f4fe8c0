// The audit log: written with the change it records, append-only, and its hash
// chain reports any entry edited, removed or reordered behind the program's back.
#include "db_test_util.h"

#include <db/audit_log.h>
#include <db/lesson_repository.h>
#include <db/maintenance.h>

#include <QJsonDocument>
#include <QtTest>

using namespace db;

class TstAuditLog : public QObject {
    Q_OBJECT
private slots:
    void changesAreAudited();
    void refusedChangeWritesNoEntry();
    void isAppendOnly();
    void chainReportsTampering_data();
    void chainReportsTampering();
};

void TstAuditLog::changesAreAudited()
{
    QTemporaryDir tmp;
    const auto p = dbtest::populatedCopy(tmp.filePath(QStringLiteral("a.sqlite")));
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    LessonRepository les(d);
    const PassThreshold t = les.setThreshold(p.admin, QStringLiteral("handling-basics"), 72.5, QStringLiteral("committee 2026-11"),
                                             QStringLiteral("raised after pilot"));
    QCOMPARE(t.version, 1);
    QCOMPARE(les.setThreshold(p.admin, QStringLiteral("handling-basics"), 75, QStringLiteral("committee"), QStringLiteral("again")).version, 2);
    QCOMPARE(les.currentThreshold(p.trainee, QStringLiteral("handling-basics"))->minScore, 75.0);
    QCOMPARE(int(les.thresholdHistory(p.trainee, QStringLiteral("handling-basics")).size()), 2);
    const auto log = listAudit(d, p.admin);
    QStringList actions;
    for (const auto& e : log) actions << e.action;
    // 4 accounts made by the admin (the first by the set-up), their cohorts, 2 thresholds.
    QCOMPARE(actions.count(QStringLiteral("account.create")), 5);
    QCOMPARE(actions.count(QStringLiteral("cohort.create")), 2);
    QCOMPARE(actions.count(QStringLiteral("threshold.set")), 2);
    QCOMPARE(log.front().actor, QStringLiteral("system"));  // the first admin, from the set-up dialog
    QCOMPARE(log.back().actor, QStringLiteral("user:%1").arg(p.admin.id));
    QCOMPARE(QJsonDocument::fromJson(log.back().details.toUtf8()).object().value(QLatin1String("min_score")).toDouble(), 75.0);
    // Names of people never appear in the log: only ids.
    for (const auto& e : log)
        for (const QString& n : {QStringLiteral("tina"), QStringLiteral("Tina"), QStringLiteral("otto"), QStringLiteral("sam")})
            QVERIFY2(!(e.details + e.object + e.actor).contains(n), qPrintable(e.details));
    const auto report = verifyAuditChain(d);
    QVERIFY(report.ok());
    QCOMPARE(report.entries, int(log.size()));
}

void TstAuditLog::refusedChangeWritesNoEntry()
{
    QTemporaryDir tmp;
    const auto p = dbtest::populatedCopy(tmp.filePath(QStringLiteral("a.sqlite")));
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    const int before = verifyAuditChain(d).entries;
    // Fails after its audit line would have been written: the whole change rolls back.
    QVERIFY_THROWS_EXCEPTION(DbError, LessonRepository(d).setThreshold(p.admin, QStringLiteral("x"), 1, QString(), QString()));
    QVERIFY_THROWS_EXCEPTION(DbError, AccountRepository(d).addToCohort(p.admin, 424242, QStringLiteral("Z")));
    QCOMPARE(verifyAuditChain(d).entries, before);
    QCOMPARE(d.scalar(QStringLiteral("SELECT COUNT(*) FROM cohorts WHERE name = 'Z'")).toInt(), 0);
}

void TstAuditLog::isAppendOnly()
{
    QTemporaryDir tmp;
    dbtest::populatedCopy(tmp.filePath(QStringLiteral("a.sqlite")));
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    QVERIFY_THROWS_EXCEPTION(DbError, d.query(QStringLiteral("UPDATE audit_log SET actor = 'someone' WHERE id = 1")));
    QVERIFY_THROWS_EXCEPTION(DbError, d.query(QStringLiteral("DELETE FROM audit_log WHERE id = 2")));
    QVERIFY(verifyAuditChain(d).ok());
}

void TstAuditLog::chainReportsTampering_data()
{
    QTest::addColumn<QString>("tamper");
    QTest::addColumn<QString>("expect");
    QTest::newRow("edit details") << "UPDATE audit_log SET details = '{\"role\":\"admin\"}' WHERE id = 3" << "entry 3 was changed";
    QTest::newRow("edit and rehash") << "REHASH 3" << "entry 4 does not follow";
    QTest::newRow("remove") << "DELETE FROM audit_log WHERE id = 3" << "entry 4 does not follow";
    QTest::newRow("remove last") << "DELETE FROM audit_log WHERE id = (SELECT MAX(id) FROM audit_log)" << "";
    QTest::newRow("reorder") << "UPDATE audit_log SET id = -id WHERE id IN (2, 3)" << "does not follow";
}

void TstAuditLog::chainReportsTampering()
{
    QFETCH(QString, tamper);
    QFETCH(QString, expect);
    QTemporaryDir tmp;
    dbtest::populatedCopy(tmp.filePath(QStringLiteral("a.sqlite")));
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    QVERIFY(verifyAuditChain(d).ok());
    // Someone with the sqlite3 shell: drops the guard and edits.
    d.query(QStringLiteral("DROP TRIGGER audit_log_no_update"));
    d.query(QStringLiteral("DROP TRIGGER audit_log_no_delete"));
    if (tamper.startsWith(QLatin1String("REHASH"))) {
        // Edits entry 3 and recomputes its own hash: the next link still breaks.
        AuditEntry e;
        QSqlQuery q = d.query(QStringLiteral("SELECT at, actor, action, object, prev_hash FROM audit_log WHERE id = 3"));
        QVERIFY(q.next());
        e = AuditEntry{3, q.value(0).toString(), q.value(1).toString(), q.value(2).toString(), q.value(3).toString(),
                       QStringLiteral("{\"role\":\"admin\"}"), q.value(4).toString(), {}};
        q.finish();
        e.hash = auditEntryHash(e);
        d.query(QStringLiteral("UPDATE audit_log SET details = ?, hash = ? WHERE id = 3"), {e.details, e.hash});
    } else {
        d.query(tamper);
    }
    const CheckReport r = checkDatabase(d);
    if (expect.isEmpty()) {
        // Cutting the tail cannot be seen from the chain alone (documented limit).
        QVERIFY(r.audit.ok());
        return;
    }
    QVERIFY(!r.ok());
    QVERIFY(!r.audit.ok());
    QVERIFY2(r.audit.breaks.front().contains(expect), qPrintable(r.audit.breaks.front()));
}

QTEST_GUILESS_MAIN(TstAuditLog)
#include "tst_audit_log.moc"
