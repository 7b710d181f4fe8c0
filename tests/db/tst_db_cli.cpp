// The administration commands of microsim-cli, run as a separate process on a
// real file: user add/list, attempts list, db check/backup/restore, and the
// default database in the user's data directory when --db is not given.
#include "db_test_util.h"

#include <db/attempt_repository.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

using namespace db;

class TstDbCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void userAddAndList();
    void userAddRefusesBadInput();
    void attemptsListOldestFirst();
    void dbCheckBackupRestore();
    void defaultDatabaseInDataDirectory();

private:
    struct Run {
        int code;
        QByteArray out, err;
    };
    Run cli(const QStringList& args, const QByteArray& stdinText = {}, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment());
    QTemporaryDir tmp_;
    QString db_;
};

TstDbCli::Run TstDbCli::cli(const QStringList& args, const QByteArray& stdinText, const QProcessEnvironment& env)
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(MICROSIM_BIN_DIR "/microsim-cli"), args);
    p.waitForStarted();
    p.write(stdinText);
    p.closeWriteChannel();
    p.waitForFinished(60000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(), p.readAllStandardError()};
}

void TstDbCli::initTestCase() { db_ = tmp_.filePath(QStringLiteral("cli.sqlite")); }

void TstDbCli::userAddAndList()
{
    auto r = cli({"--db", db_, "user", "add", "root", "--role", "admin", "--password-stdin"}, "admin-pass-1\n");
    QVERIFY2(r.code == 0, r.err.constData());
    r = cli({"--db", db_, "user", "add", "sam", "--role", "supervisor", "--password-stdin", "--cohort", "2026-A"}, "sam-pass-11\n");
    QVERIFY2(r.code == 0, r.err.constData());
    r = cli({"--db", db_, "user", "add", "tina", "--role", "trainee", "--password-stdin", "--cohort", "2026-A"}, "tina-pass-1\n");
    QVERIFY2(r.code == 0, r.err.constData());
    r = cli({"--db", db_, "user", "add", "otto", "--role", "trainee", "--password-stdin", "--cohort=2026-B", "--json"}, "otto-pass-1\n");
    QVERIFY2(r.code == 0, r.err.constData());
    QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QLatin1String("cohorts")).toArray().first().toString(), QStringLiteral("2026-B"));
    r = cli({"--db", db_, "user", "list", "--json"});
    QCOMPARE(r.code, 0);
    const QJsonArray users = QJsonDocument::fromJson(r.out).array();
    QCOMPARE(users.size(), 4);
    QStringList names, roles;
    for (const auto& u : users) {
        names << u.toObject().value(QLatin1String("name")).toString();
        roles << u.toObject().value(QLatin1String("role")).toString();
    }
    QCOMPARE(names, (QStringList{"otto", "root", "sam", "tina"}));
    QCOMPARE(roles, (QStringList{"trainee", "admin", "supervisor", "trainee"}));
    QCOMPARE(users[2].toObject().value(QLatin1String("cohorts")).toArray().first().toString(), QStringLiteral("2026-A"));
    // The password given on stdin works, and is nowhere in the file.
    Database d(db_);
    QVERIFY(AccountRepository(d).authenticate(QStringLiteral("tina"), QStringLiteral("tina-pass-1")));
    QVERIFY(!dbtest::readWithSidecars(db_).contains("tina-pass-1"));
}

void TstDbCli::userAddRefusesBadInput()
{
    QCOMPARE(cli({"--db", db_, "user", "add", "x1", "--role", "trainee"}, "password-1\n").code, 2);        // no --password-stdin
    QCOMPARE(cli({"--db", db_, "user", "add", "x2", "--role", "wizard", "--password-stdin"}, "password-1\n").code, 2);
    QCOMPARE(cli({"--db", db_, "user", "add", "x3", "--role", "trainee", "--password-stdin"}, "").code, 2);  // nothing on stdin
    const auto taken = cli({"--db", db_, "user", "add", "tina", "--role", "trainee", "--password-stdin"}, "password-1\n");
    QCOMPARE(taken.code, 1);
    QVERIFY(taken.err.contains("taken"));
}

void TstDbCli::attemptsListOldestFirst()
{
    {
        Database d(db_);
        const User admin = User::localAdministrator();
        AccountRepository acc(d);
        const qint64 tina = acc.findUser(admin, QStringLiteral("tina"))->id;
        const qint64 otto = acc.findUser(admin, QStringLiteral("otto"))->id;
        AttemptRepository att(d);
        AttemptStart lesson;
        lesson.userId = tina;
        lesson.lessonId = QStringLiteral("handling-basics");
        lesson.lessonVersion = 1;
        lesson.lessonContentHash = QStringLiteral("abc");
        const qint64 a1 = att.start(admin, lesson);
        AttemptBatch b;
        b.events.resize(3, EventRecord{0, 0.0, QStringLiteral("grasp"), {}});
        AttemptResult r;
        r.score = 55.5;
        r.passed = false;
        att.finish(admin, a1, r, b);
        AttemptStart practice;
        practice.userId = otto;
        practice.sceneName = QStringLiteral("two-vessels");
        const qint64 a2 = att.start(admin, practice);
        // A crashed run: still `running`, heartbeat long ago.
        d.query(QStringLiteral("UPDATE attempts SET heartbeat_at = '2000-01-01T00:00:00.000Z' WHERE id = ?"), {a2});
        lesson.userId = tina;
        att.start(admin, lesson);  // running now, fresh heartbeat
    }
    auto r = cli({"--db", db_, "attempts", "list", "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonArray all = QJsonDocument::fromJson(r.out).array();
    QCOMPARE(all.size(), 3);
    for (const char* key : {"id", "user", "lesson", "scene", "state", "score", "passed", "valid", "events"})
        QVERIFY2(all[0].toObject().contains(QLatin1String(key)), key);
    QCOMPARE(all[0].toObject().value(QLatin1String("user")).toString(), QStringLiteral("tina"));
    QCOMPARE(all[0].toObject().value(QLatin1String("lesson")).toString(), QStringLiteral("handling-basics"));
    QCOMPARE(all[0].toObject().value(QLatin1String("state")).toString(), QStringLiteral("completed"));
    QCOMPARE(all[0].toObject().value(QLatin1String("score")).toDouble(), 55.5);
    QCOMPARE(all[0].toObject().value(QLatin1String("passed")).toBool(true), false);
    QCOMPARE(all[0].toObject().value(QLatin1String("valid")).toBool(), true);
    QCOMPARE(all[0].toObject().value(QLatin1String("events")).toInt(), 3);
    QCOMPARE(all[1].toObject().value(QLatin1String("scene")).toString(), QStringLiteral("two-vessels"));
    QVERIFY(all[1].toObject().value(QLatin1String("lesson")).isNull());
    QCOMPARE(all[1].toObject().value(QLatin1String("state")).toString(), QStringLiteral("interrupted"));
    QCOMPARE(all[2].toObject().value(QLatin1String("state")).toString(), QStringLiteral("running"));
    QVERIFY(all[2].toObject().value(QLatin1String("score")).isNull());
    for (int i = 1; i < all.size(); ++i)
        QVERIFY(all[i].toObject().value(QLatin1String("id")).toInt() > all[i - 1].toObject().value(QLatin1String("id")).toInt());
    r = cli({"--db", db_, "attempts", "list", "--user", "tina", "--json"});
    QCOMPARE(QJsonDocument::fromJson(r.out).array().size(), 2);
    QCOMPARE(cli({"--db", db_, "attempts", "list", "--user", "nobody", "--json"}).code, 1);
}

void TstDbCli::dbCheckBackupRestore()
{
    auto r = cli({"--db", db_, "db", "check", "--json"});
    QVERIFY2(r.code == 0, r.out.constData());
    QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o.value(QLatin1String("ok")).toBool(), true);
    QCOMPARE(o.value(QLatin1String("integrity")).toString(), QStringLiteral("ok"));
    QVERIFY(o.value(QLatin1String("audit")).toObject().value(QLatin1String("entries")).toInt() > 4);

    const QString backup = tmp_.filePath(QStringLiteral("cli-backup.sqlite"));
    r = cli({"--db", db_, "db", "backup", backup});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY(QFileInfo::exists(backup));
    QCOMPARE(cli({"--db", db_, "db", "backup", backup}).code, 1);  // never overwrites

    // Tamper with the audit log behind the program's back: check says so.
    {
        Database d(db_);
        d.query(QStringLiteral("DROP TRIGGER audit_log_no_update"));
        d.query(QStringLiteral("UPDATE audit_log SET details = '{}' WHERE id = 2"));
    }
    r = cli({"--db", db_, "db", "check", "--json"});
    QCOMPARE(r.code, 1);
    o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o.value(QLatin1String("ok")).toBool(), false);
    QVERIFY(o.value(QLatin1String("audit")).toObject().value(QLatin1String("breaks")).toArray().first().toString().contains(QLatin1String("entry 2")));
    r = cli({"--db", db_, "db", "check"});
    QVERIFY(r.out.contains("AUDIT CHAIN BROKEN"));

    r = cli({"--db", db_, "db", "restore", backup, "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    const QString aside = QJsonDocument::fromJson(r.out).object().value(QLatin1String("set_aside")).toString();
    QVERIFY(QFileInfo::exists(aside));
    QCOMPARE(cli({"--db", db_, "db", "check"}).code, 0);
}

void TstDbCli::defaultDatabaseInDataDirectory()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    const QString data = tmp_.filePath(QStringLiteral("xdg-data"));
    env.insert(QStringLiteral("XDG_DATA_HOME"), data);
    const auto r = cli({"user", "add", "root", "--role", "admin", "--password-stdin"}, "admin-pass-1\n", env);
    QVERIFY2(r.code == 0, r.err.constData());
    const QString expected = data + QStringLiteral("/MicroSim/MicroSim/microsim.sqlite");
    QVERIFY2(QFileInfo::exists(expected), qPrintable(expected));
    QCOMPARE(QJsonDocument::fromJson(cli({"user", "list", "--json"}, {}, env).out).array().size(), 1);
    QCOMPARE(cli({"db", "check"}, {}, env).code, 0);
}

QTEST_GUILESS_MAIN(TstDbCli)
#include "tst_db_cli.moc"
