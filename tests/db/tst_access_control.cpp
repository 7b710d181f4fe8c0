// Access control in the data layer: every repository call, run as the owning
// trainee, another trainee, the trainee's supervisor, a supervisor of another
// cohort and an admin, with the expected allow/deny.
#include "db_test_util.h"

#include <db/attempt_repository.h>
#include <db/audit_log.h>
#include <db/lesson_repository.h>
#include <db/maintenance.h>
#include <db/settings_repository.h>
#include <db/trainee_data.h>

#include <QtTest>

#include <functional>
#include <map>

using namespace db;

class TstAccessControl : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void matrix_data();
    void matrix();
    void forgedRoleGainsNothing();
    void listsOnlyWhatMayBeSeen();

private:
    User actorNamed(const QString& n) const;
    qint64 runningAttemptOfTrainee();
    qint64 victimTrainee();
    bool run(const QString& op, const User& actor);

    QTemporaryDir tmp_;
    std::unique_ptr<Database> db_;
    dbtest::Population p_;
    qint64 attempt_ = 0;  // tina's finished attempt with events, metrics, a chunk
    int counter_ = 0;
};

void TstAccessControl::initTestCase()
{
    db_ = std::make_unique<Database>(tmp_.filePath(QStringLiteral("acl.sqlite")));
    p_ = dbtest::populate(*db_);
    AttemptRepository att(*db_);
    AttemptStart s;
    s.userId = p_.trainee.id;
    s.lessonId = QStringLiteral("handling-basics");
    s.lessonVersion = 1;
    s.lessonContentHash = QStringLiteral("feedbeef");
    attempt_ = att.start(p_.trainee, s);
    AttemptBatch b;
    b.events.push_back(EventRecord{0, 0.25, QStringLiteral("grasp"), QStringLiteral("{}")});
    b.metrics.push_back(MetricRecord{QStringLiteral("time"), 12.5, QStringLiteral("s")});
    b.chunks.push_back(RecordingChunk{0, 0.0, 0.5, QStringLiteral("test/1"), QByteArray("\x01\x02", 2)});
    att.finish(p_.trainee, attempt_, AttemptResult{AttemptState::Completed, 80.0, true, true, {}}, b);
}

User TstAccessControl::actorNamed(const QString& n) const
{
    if (n == QLatin1String("owner")) return p_.trainee;
    if (n == QLatin1String("other-trainee")) return p_.otherTrainee;
    if (n == QLatin1String("supervisor")) return p_.supervisor;
    if (n == QLatin1String("other-supervisor")) return p_.otherSupervisor;
    return p_.admin;
}

qint64 TstAccessControl::runningAttemptOfTrainee()
{
    AttemptStart s;
    s.userId = p_.trainee.id;
    s.sceneName = QStringLiteral("two-vessels");
    return AttemptRepository(*db_).start(p_.trainee, s);
}

qint64 TstAccessControl::victimTrainee()
{
    // Straight SQL with a placeholder hash: no hashing cost, nobody logs in as it.
    const QString name = QStringLiteral("victim%1").arg(++counter_);
    const qint64 id = db_->scalar(QStringLiteral("INSERT INTO users (name, display_name, role, password_hash, active, created_at) "
                                                 "VALUES (?, ?, 'trainee', 'x', 1, ?) RETURNING id"),
                                  {name, name, utcNow()})
                          .toLongLong();
    db_->query(QStringLiteral("INSERT INTO cohort_members (cohort_id, user_id) SELECT id, ? FROM cohorts WHERE name = 'A'"), {id});
    return id;
}

// True when the call went through (and, for reads that filter, the record was visible).
bool TstAccessControl::run(const QString& op, const User& actor)
{
    Database& d = *db_;
    AttemptRepository att(d);
    AccountRepository acc(d);
    LessonRepository les(d);
    SettingsRepository set(d);
    const std::map<QString, std::function<bool()>> ops{
        {"attempts.list(user)", [&] { return !att.list(actor, p_.trainee.id).empty(); }},
        {"attempts.list(all) shows it", [&] {
             for (const auto& a : att.list(actor))
                 if (a.id == attempt_) return true;
             return false;
         }},
        {"attempts.get", [&] { return att.get(actor, attempt_).has_value(); }},
        {"attempts.events", [&] { return att.events(actor, attempt_).size() == 1; }},
        {"attempts.metrics", [&] { return att.metrics(actor, attempt_).size() == 1; }},
        {"attempts.recordingChunks", [&] { return att.recordingChunks(actor, attempt_).size() == 1; }},
        {"attempts.start", [&] {
             AttemptStart s;
             s.userId = p_.trainee.id;
             s.sceneName = QStringLiteral("two-vessels");
             return att.start(actor, s) > 0;
         }},
        {"attempts.append", [&] {
             AttemptBatch b;
             b.events.push_back(EventRecord{0, 1.0, QStringLiteral("poke"), QStringLiteral("{}")});
             att.append(actor, runningAttemptOfTrainee(), b);
             return true;
         }},
        {"attempts.heartbeat", [&] { att.heartbeat(actor, runningAttemptOfTrainee()); return true; }},
        {"attempts.finish", [&] { att.finish(actor, runningAttemptOfTrainee(), AttemptResult{}); return true; }},
        {"attempts.invalidate", [&] { att.invalidate(actor, attempt_, QStringLiteral("tracker dropped out")); return true; }},
        {"accounts.createUser", [&] {
             acc.createUser(actor, QStringLiteral("new%1").arg(++counter_), QString(), Role::Trainee, QStringLiteral("password-x1"));
             return true;
         }},
        {"accounts.setActive", [&] { acc.setActive(actor, p_.otherTrainee.id, true); return true; }},
        {"accounts.resetPassword", [&] { acc.resetPassword(actor, victimTrainee(), QStringLiteral("password-x2")); return true; }},
        {"accounts.addToCohort", [&] { acc.addToCohort(actor, victimTrainee(), QStringLiteral("C")); return true; }},
        {"accounts.removeFromCohort", [&] { acc.removeFromCohort(actor, victimTrainee(), QStringLiteral("A")); return true; }},
        {"accounts.listUsers shows owner", [&] {
             for (const auto& u : acc.listUsers(actor))
                 if (u.id == p_.trainee.id) return true;
             return false;
         }},
        {"accounts.findUser(owner)", [&] { return acc.findUser(actor, QStringLiteral("tina")).has_value(); }},
        {"accounts.userById(owner)", [&] { return acc.userById(actor, p_.trainee.id).has_value(); }},
        {"lessons.registerLessonVersion", [&] {
             return les.registerLessonVersion(actor, QStringLiteral("handling-basics"), 1, QStringLiteral("feedbeef")) > 0;
         }},
        {"lessons.setThreshold", [&] {
             les.setThreshold(actor, QStringLiteral("handling-basics"), 70.0, QStringLiteral("test"), QStringLiteral("matrix"));
             return true;
         }},
        {"lessons.currentThreshold", [&] { les.currentThreshold(actor, QStringLiteral("handling-basics")); return true; }},
        {"lessons.thresholdHistory", [&] { les.thresholdHistory(actor, QStringLiteral("handling-basics")); return true; }},
        {"settings.setValue", [&] { set.setValue(actor, QStringLiteral("ui.language"), QStringLiteral("de")); return true; }},
        {"audit.list", [&] { return !listAudit(d, actor).empty(); }},
        {"maintenance.backup", [&] {
             backupDatabase(d, actor, tmp_.filePath(QStringLiteral("b%1.sqlite").arg(++counter_)));
             return true;
         }},
        {"trainee.export(owner)", [&] { return !exportTraineeData(d, actor, p_.trainee.id).isEmpty(); }},
        {"trainee.delete", [&] { deleteTraineeData(d, actor, victimTrainee()); return true; }},
    };
    const auto it = ops.find(op);
    if (it == ops.end()) qFatal("unknown op %s", qPrintable(op));
    try {
        return it->second();
    } catch (const AccessDenied&) {
        return false;
    }
}

void TstAccessControl::matrix_data()
{
    QTest::addColumn<QString>("op");
    QTest::addColumn<QString>("actor");
    QTest::addColumn<bool>("allowed");
    const QStringList actors{"owner", "other-trainee", "supervisor", "other-supervisor", "admin"};
    // Expected outcome per actor, in the order above.
    const std::vector<std::pair<QString, QString>> table{
        {"attempts.list(user)", "YNYNY"},
        {"attempts.list(all) shows it", "YNYNY"},
        {"attempts.get", "YNYNY"},
        {"attempts.events", "YNYNY"},
        {"attempts.metrics", "YNYNY"},
        {"attempts.recordingChunks", "YNYNY"},
        {"attempts.start", "YNNNY"},
        {"attempts.append", "YNNNY"},
        {"attempts.heartbeat", "YNNNY"},
        {"attempts.finish", "YNNNY"},
        {"attempts.invalidate", "NNYNY"},
        {"accounts.createUser", "NNNNY"},
        {"accounts.setActive", "NNNNY"},
        {"accounts.resetPassword", "NNNNY"},
        {"accounts.addToCohort", "NNNNY"},
        {"accounts.removeFromCohort", "NNNNY"},
        {"accounts.listUsers shows owner", "YNYNY"},
        {"accounts.findUser(owner)", "YNYNY"},
        {"accounts.userById(owner)", "YNYNY"},
        {"lessons.registerLessonVersion", "YYYYY"},
        {"lessons.setThreshold", "NNNNY"},
        {"lessons.currentThreshold", "YYYYY"},
        {"lessons.thresholdHistory", "YYYYY"},
        {"settings.setValue", "NNNNY"},
        {"audit.list", "NNNNY"},
        {"maintenance.backup", "NNNNY"},
        {"trainee.export(owner)", "YNYNY"},
        {"trainee.delete", "NNNNY"},
    };
    for (const auto& [op, expected] : table)
        for (int i = 0; i < actors.size(); ++i)
            QTest::newRow(qPrintable(op + QLatin1Char(' ') + actors[i])) << op << actors[i] << (expected[i] == QLatin1Char('Y'));
}

void TstAccessControl::matrix()
{
    QFETCH(QString, op);
    QFETCH(QString, actor);
    QFETCH(bool, allowed);
    const int auditBefore = db_->scalar(QStringLiteral("SELECT COUNT(*) FROM audit_log")).toInt();
    const bool got = run(op, actorNamed(actor));
    QCOMPARE(got, allowed);
    // A refused change leaves no trace in the audit log either.
    if (!allowed) QCOMPARE(db_->scalar(QStringLiteral("SELECT COUNT(*) FROM audit_log")).toInt(), auditBefore);
}

void TstAccessControl::forgedRoleGainsNothing()
{
    // The role comes from the file, not from the object the caller hands in.
    User forged = p_.trainee;
    forged.role = Role::Admin;
    QVERIFY_THROWS_EXCEPTION(AccessDenied, listAudit(*db_, forged));
    User forgedOther = p_.otherTrainee;
    forgedOther.role = Role::Admin;
    QVERIFY_THROWS_EXCEPTION(AccessDenied, AttemptRepository(*db_).events(forgedOther, attempt_));
    User unknown;
    unknown.id = 999999;
    unknown.role = Role::Admin;
    QVERIFY_THROWS_EXCEPTION(AccessDenied, AttemptRepository(*db_).list(unknown));
}

void TstAccessControl::listsOnlyWhatMayBeSeen()
{
    AttemptStart s;
    s.userId = p_.otherTrainee.id;
    s.sceneName = QStringLiteral("two-vessels");
    AttemptRepository att(*db_);
    const qint64 ottos = att.start(p_.otherTrainee, s);
    for (const auto& a : att.list(p_.trainee)) QCOMPARE(a.userId, p_.trainee.id);
    for (const auto& a : att.list(p_.supervisor)) QVERIFY(a.userId != p_.otherTrainee.id);
    bool seen = false;
    for (const auto& a : att.list(p_.otherSupervisor)) {
        QVERIFY(a.userId != p_.trainee.id);
        seen |= a.id == ottos;
    }
    QVERIFY(seen);
    // Users: a supervisor sees themselves and cohort A, never cohort B.
    for (const auto& u : AccountRepository(*db_).listUsers(p_.supervisor)) QVERIFY(u.id != p_.otherTrainee.id && u.id != p_.otherSupervisor.id);
    QCOMPARE(int(AccountRepository(*db_).listUsers(p_.trainee).size()), 1);
}

QTEST_GUILESS_MAIN(TstAccessControl)
#include "tst_access_control.moc"
