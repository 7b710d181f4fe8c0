// `microsim-cli [--db PATH] db check|backup FILE|restore FILE [--json]`:
// integrity, foreign keys and the audit hash chain; consistent copies; restore
// with the current file set aside (never overwritten).
#include "cli_command.h"

#include <db/database.h>
#include <db/maintenance.h>
#include <db/migrations.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace microsim::cli {
namespace {

QString dbPathOf(const CliContext& ctx) { return ctx.dbPath.value_or(db::Database::defaultPath()); }
void printJson(const QJsonObject& o) { printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented))); }

QJsonArray toArray(const std::vector<QString>& v)
{
    QJsonArray a;
    for (const auto& s : v) a.append(s);
    return a;
}

int dbCheck(const CliContext& ctx, bool json)
{
    const QString path = dbPathOf(ctx);
    QJsonObject o{{"path", QFileInfo(path).absoluteFilePath()}, {"newest_schema_version", db::newestSchemaVersion()}};
    if (!QFileInfo::exists(path)) {
        printErr(QStringLiteral("there is no database at %1").arg(path));
        return 1;
    }
    try {
        db::OpenOptions opt;
        opt.create = false;
        opt.migrate = false;          // check the file as it is
        opt.checkIntegrity = false;   // reported below instead of thrown
        opt.sweepInterrupted = false; // counted below
        db::Database d(path, opt);
        const db::CheckReport r = db::checkDatabase(d);
        o.insert(QStringLiteral("schema_version"), r.schemaVersion);
        o.insert(QStringLiteral("integrity"), r.integrity.isEmpty() ? QJsonValue(QStringLiteral("ok")) : QJsonValue(QJsonArray::fromStringList(r.integrity)));
        o.insert(QStringLiteral("foreign_keys"), QJsonArray::fromStringList(r.foreignKeys));
        o.insert(QStringLiteral("audit"), QJsonObject{{"entries", r.audit.entries}, {"head", r.audit.head}, {"breaks", toArray(r.audit.breaks)}});
        o.insert(QStringLiteral("interrupted_marked"), r.interruptedNow);
        o.insert(QStringLiteral("ok"), r.ok());
        if (json) {
            printJson(o);
        } else {
            QString text = QStringLiteral("%1: schema %2 of %3, integrity %4, %5 audit entries")
                               .arg(r.path)
                               .arg(r.schemaVersion)
                               .arg(db::newestSchemaVersion())
                               .arg(r.integrity.isEmpty() ? QStringLiteral("ok") : r.integrity.join(QLatin1String("; ")))
                               .arg(r.audit.entries);
            for (const auto& b : r.audit.breaks) text += QStringLiteral("\nAUDIT CHAIN BROKEN: %1").arg(b);
            for (const auto& f : r.foreignKeys) text += QStringLiteral("\nforeign key: %1").arg(f);
            if (r.interruptedNow) text += QStringLiteral("\nmarked %1 stale running attempt(s) interrupted").arg(r.interruptedNow);
            text += r.ok() ? QStringLiteral("\nok") : QStringLiteral("\nNOT OK");
            printOut(text);
        }
        return r.ok() ? 0 : 1;
    } catch (const db::IntegrityError& e) {
        o.insert(QStringLiteral("integrity"), QJsonArray::fromStringList(e.problems()));
        o.insert(QStringLiteral("ok"), false);
        if (json) printJson(o);
        printErr(e.message());
        return 1;
    }
}

int runDb(const CliContext& ctx)
{
    QStringList args = ctx.args;
    const char* usage = "usage: microsim-cli [--db PATH] db check [--json] | db backup FILE [--json] | db restore FILE [--json]";
    if (args.isEmpty()) return usageError(QString::fromLatin1(usage));
    const QString sub = args.takeFirst();
    const bool json = takeFlag(args, QStringLiteral("--json"));
    try {
        if (sub == QLatin1String("check")) {
            if (!args.isEmpty()) return usageError(QString::fromLatin1(usage));
            return dbCheck(ctx, json);
        }
        if (sub == QLatin1String("backup")) {
            if (args.size() != 1) return usageError(QString::fromLatin1(usage));
            db::Database d(dbPathOf(ctx));
            const QString file = db::backupDatabase(d, db::User::localAdministrator(), args.first());
            if (json)
                printJson(QJsonObject{{"database", d.path()}, {"backup", file}, {"bytes", QFileInfo(file).size()}});
            else
                printOut(QStringLiteral("backed up %1 to %2").arg(d.path(), file));
            return 0;
        }
        if (sub == QLatin1String("restore")) {
            if (args.size() != 1) return usageError(QString::fromLatin1(usage));
            const QString target = QFileInfo(dbPathOf(ctx)).absoluteFilePath();
            const db::RestoreResult r = db::restoreDatabase(args.first(), target);
            if (json)
                printJson(QJsonObject{{"database", target},
                                      {"restored_from", QFileInfo(args.first()).absoluteFilePath()},
                                      {"set_aside", r.setAside.isEmpty() ? QJsonValue() : QJsonValue(r.setAside)},
                                      {"schema_version", r.schemaVersion}});
            else
                printOut(QStringLiteral("restored %1 from %2%3")
                             .arg(target, args.first(),
                                  r.setAside.isEmpty() ? QString() : QStringLiteral("; the previous file is kept as %1").arg(r.setAside)));
            return 0;
        }
    } catch (const db::DbError& e) {
        printErr(e.message());
        return 1;
    }
    return usageError(QStringLiteral("unknown 'db' sub-command '%1' (check, backup, restore)").arg(sub));
}

const CliRegistration reg{{"db", "check, back up or restore the database (check, backup, restore)", &runDb}};

}  // namespace
}  // namespace microsim::cli
