#include "migrations.h"

#include "database.h"
#include "maintenance.h"

#include <QDir>
#include <QFileInfo>
#include <QStringList>

#include <vector>

namespace db {

namespace {

struct Step {
    const char* title;
    QStringList (*statements)(const SqlDialect& d);
};

// Version 1: accounts, cohorts, settings and the audit log.
QStringList step1(const SqlDialect& d)
{
    QStringList s{
        QStringLiteral("CREATE TABLE schema_version ("
                       " version INTEGER PRIMARY KEY,"
                       " applied_at TEXT NOT NULL)"),
        QStringLiteral("CREATE TABLE users ("
                       " id ${ID},"
                       " name TEXT NOT NULL UNIQUE,"
                       " display_name TEXT NOT NULL,"
                       " role TEXT NOT NULL CHECK (role IN ('trainee','supervisor','admin')),"
                       " password_hash TEXT NOT NULL,"
                       " active INTEGER NOT NULL DEFAULT 1 CHECK (active IN (0,1)),"
                       " created_at TEXT NOT NULL)"),
        QStringLiteral("CREATE TABLE cohorts ("
                       " id ${ID},"
                       " name TEXT NOT NULL UNIQUE,"
                       " created_at TEXT NOT NULL)"),
        // A trainee belongs to at most one cohort; a supervisor supervises any
        // number. What a membership means follows from the user's role.
        QStringLiteral("CREATE TABLE cohort_members ("
                       " cohort_id INTEGER NOT NULL REFERENCES cohorts(id),"
                       " user_id INTEGER NOT NULL REFERENCES users(id),"
                       " PRIMARY KEY (cohort_id, user_id))"),
        QStringLiteral("CREATE INDEX cohort_members_user ON cohort_members (user_id)"),
        QStringLiteral("CREATE TABLE settings ("
                       " setting_key TEXT PRIMARY KEY,"
                       " setting_value TEXT NOT NULL)"),
        // Append-only; hash = SHA-256 over prev_hash and the entry's fields.
        QStringLiteral("CREATE TABLE audit_log ("
                       " id ${ID},"
                       " at TEXT NOT NULL,"
                       " actor TEXT NOT NULL,"
                       " action TEXT NOT NULL,"
                       " object TEXT NOT NULL,"
                       " details TEXT NOT NULL,"
                       " prev_hash TEXT NOT NULL,"
                       " hash TEXT NOT NULL UNIQUE)"),
    };
    s << d.appendOnlyGuard(QStringLiteral("audit_log"));
    return s;
}

// Version 2: lessons, pass thresholds, attempts and what an attempt records.
QStringList step2(const SqlDialect&)
{
    return {
        QStringLiteral("CREATE TABLE lessons ("
                       " id ${ID},"
                       " lesson_key TEXT NOT NULL UNIQUE,"
                       " title TEXT NOT NULL)"),
        QStringLiteral("CREATE TABLE lesson_versions ("
                       " id ${ID},"
                       " lesson_id INTEGER NOT NULL REFERENCES lessons(id),"
                       " version INTEGER NOT NULL,"
                       " content_hash TEXT NOT NULL,"
                       " registered_at TEXT NOT NULL,"
                       " UNIQUE (lesson_id, version))"),
        // Versioned per lesson: a change adds a row, the newest version applies.
        QStringLiteral("CREATE TABLE pass_thresholds ("
                       " id ${ID},"
                       " lesson_id INTEGER NOT NULL REFERENCES lessons(id),"
                       " version INTEGER NOT NULL,"
                       " min_score DOUBLE PRECISION NOT NULL,"
                       " source TEXT NOT NULL,"
                       " set_by TEXT NOT NULL,"
                       " set_at TEXT NOT NULL,"
                       " reason TEXT NOT NULL,"
                       " UNIQUE (lesson_id, version))"),
        QStringLiteral("CREATE TABLE attempts ("
                       " id ${ID},"
                       " user_id INTEGER NOT NULL REFERENCES users(id),"
                       " lesson_version_id INTEGER REFERENCES lesson_versions(id),"
                       " scene_name TEXT,"
                       " scene_hash TEXT,"
                       " threshold_id INTEGER REFERENCES pass_thresholds(id),"
                       " program_version TEXT NOT NULL,"
                       " simcore_version TEXT NOT NULL,"
                       " started_at TEXT NOT NULL,"
                       " ended_at TEXT,"
                       " heartbeat_at TEXT NOT NULL,"
                       " state TEXT NOT NULL CHECK (state IN ('running','completed','aborted','interrupted')),"
                       " score DOUBLE PRECISION,"
                       " passed INTEGER CHECK (passed IN (0,1)),"
                       " valid INTEGER NOT NULL DEFAULT 1 CHECK (valid IN (0,1)),"
                       " invalid_reasons TEXT NOT NULL DEFAULT '',"
                       " CHECK (lesson_version_id IS NOT NULL OR scene_name IS NOT NULL))"),
        QStringLiteral("CREATE INDEX attempts_user ON attempts (user_id, started_at)"),
        QStringLiteral("CREATE INDEX attempts_state ON attempts (state)"),
        QStringLiteral("CREATE TABLE metric_values ("
                       " id ${ID},"
                       " attempt_id INTEGER NOT NULL REFERENCES attempts(id) ON DELETE CASCADE,"
                       " name TEXT NOT NULL,"
                       " value DOUBLE PRECISION NOT NULL,"
                       " unit TEXT NOT NULL)"),
        QStringLiteral("CREATE INDEX metric_values_attempt ON metric_values (attempt_id)"),
        QStringLiteral("CREATE TABLE events ("
                       " id ${ID},"
                       " attempt_id INTEGER NOT NULL REFERENCES attempts(id) ON DELETE CASCADE,"
                       " seq INTEGER NOT NULL,"
                       " t_s DOUBLE PRECISION NOT NULL,"
                       " type TEXT NOT NULL,"
                       " payload TEXT NOT NULL,"
                       " UNIQUE (attempt_id, seq))"),
        QStringLiteral("CREATE TABLE recording_chunks ("
                       " id ${ID},"
                       " attempt_id INTEGER NOT NULL REFERENCES attempts(id) ON DELETE CASCADE,"
                       " seq INTEGER NOT NULL,"
                       " t0_s DOUBLE PRECISION NOT NULL,"
                       " t1_s DOUBLE PRECISION NOT NULL,"
                       " format TEXT NOT NULL,"
                       " data ${BLOB} NOT NULL,"
                       " UNIQUE (attempt_id, seq))"),
    };
}

// Version 3: login lockout state and password age on accounts.
QStringList step3(const SqlDialect&)
{
    return {
        QStringLiteral("ALTER TABLE users ADD COLUMN failed_logins INTEGER NOT NULL DEFAULT 0"),
        QStringLiteral("ALTER TABLE users ADD COLUMN locked_until TEXT"),
        QStringLiteral("ALTER TABLE users ADD COLUMN last_login_at TEXT"),
        QStringLiteral("ALTER TABLE users ADD COLUMN password_changed_at TEXT"),
        QStringLiteral("UPDATE users SET password_changed_at = created_at"),
    };
}

const std::vector<Step>& steps()
{
    static const std::vector<Step> s{
        {"accounts, cohorts, settings, audit log", &step1},
        {"lessons, pass thresholds, attempts, metrics, events, recordings", &step2},
        {"login lockout and password age", &step3},
    };
    return s;
}

}  // namespace

int newestSchemaVersion() { return int(steps().size()); }
int attemptsSchemaVersion() { return 2; }

QString schemaStepTitle(int version)
{
    if (version < 1 || version > newestSchemaVersion()) return {};
    return QString::fromLatin1(steps()[std::size_t(version - 1)].title);
}

int currentSchemaVersion(Database& db)
{
    const QVariant exists = db.scalar(QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?"),
                                      {QStringLiteral("schema_version")});
    if (exists.toInt() == 0) return 0;
    return db.scalar(QStringLiteral("SELECT MAX(version) FROM schema_version")).toInt();
}

QString migrate(Database& db, int target, const QString& backupDir)
{
    const int current = currentSchemaVersion(db);
    if (target > newestSchemaVersion() || target < current)
        throw DbError(QStringLiteral("cannot migrate %1 from version %2 to %3").arg(db.path()).arg(current).arg(target));
    if (current == target) return {};
    QString backup;
    if (current > 0) {
        QDir().mkpath(backupDir);
        backup = QStringLiteral("%1/%2.schema-v%3.%4.sqlite")
                     .arg(backupDir, QFileInfo(db.path()).completeBaseName())
                     .arg(current)
                     .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddTHHmmsszzzZ")));
        writeBackup(db, backup);
    }
    for (int v = current + 1; v <= target; ++v) {
        WriteTransaction tx(db);
        for (const QString& sql : steps()[std::size_t(v - 1)].statements(db.dialect())) db.query(db.dialect().expand(sql));
        db.query(QStringLiteral("INSERT INTO schema_version (version, applied_at) VALUES (?, ?)"), {v, utcNow()});
        tx.commit();
    }
    return backup;
}

}  // namespace db
