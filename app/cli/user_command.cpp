// `microsim-cli [--db PATH] user add|list|passwd|activate|deactivate|export|delete`:
// headless account administration. The command line acts as the local
// administrator of the database file it can open (as the sqlite3 shell would);
// passwords are read from stdin only, never from the command line.
#include "cli_command.h"

#include <db/account_repository.h>
#include <db/database.h>
#include <db/trainee_data.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

namespace microsim::cli {
namespace {

QString dbPathOf(const CliContext& ctx) { return ctx.dbPath.value_or(db::Database::defaultPath()); }

std::optional<QString> readPasswordFromStdin()
{
    QTextStream in(stdin);
    QString line = in.readLine();
    while (line.endsWith(QLatin1Char('\r'))) line.chop(1);
    if (line.isEmpty()) return std::nullopt;
    return line;
}

QJsonObject userJson(const db::User& u, db::AccountRepository& acc)
{
    const db::LockoutState l = acc.lockoutState(u.name);
    return QJsonObject{{"id", u.id},
                       {"name", u.name},
                       {"display_name", u.displayName},
                       {"role", db::roleName(u.role)},
                       {"active", u.active},
                       {"cohorts", QJsonArray::fromStringList(u.cohorts)},
                       {"created_at", u.createdAt},
                       {"failed_logins", l.failedLogins},
                       {"locked_until", l.lockedUntil.isValid() ? QJsonValue(db::utcText(l.lockedUntil)) : QJsonValue()}};
}

void printJson(const QJsonDocument& d) { printOut(QString::fromUtf8(d.toJson(QJsonDocument::Indented))); }

std::optional<db::User> findByName(db::AccountRepository& acc, const QString& name)
{
    return acc.findUser(db::User::localAdministrator(), name);
}

int userAdd(const CliContext& ctx, QStringList args)
{
    const char* usage = "usage: microsim-cli [--db PATH] user add NAME --role trainee|supervisor|admin --password-stdin "
                        "[--cohort NAME] [--display-name TEXT] [--json]";
    bool missing = false;
    const bool json = takeFlag(args, QStringLiteral("--json"));
    const bool fromStdin = takeFlag(args, QStringLiteral("--password-stdin"));
    const auto roleText = takeOption(args, QStringLiteral("--role"), &missing);
    if (missing) return usageError(QString::fromLatin1(usage));
    const auto cohort = takeOption(args, QStringLiteral("--cohort"), &missing);
    if (missing) return usageError(QString::fromLatin1(usage));
    const auto display = takeOption(args, QStringLiteral("--display-name"), &missing);
    if (missing) return usageError(QString::fromLatin1(usage));
    if (args.size() != 1 || args.first().startsWith(QLatin1String("--")) || !roleText)
        return usageError(QString::fromLatin1(usage));
    db::Role role;
    if (!db::parseRole(*roleText, &role)) return usageError(QStringLiteral("unknown role '%1' (trainee, supervisor, admin)").arg(*roleText));
    if (!fromStdin) return usageError(QStringLiteral("give the password on stdin with --password-stdin (never on the command line)"));
    const auto password = readPasswordFromStdin();
    if (!password) return usageError(QStringLiteral("no password on stdin"));
    db::Database d(dbPathOf(ctx));
    db::AccountRepository acc(d);
    const db::User u = acc.createUser(db::User::localAdministrator(), args.first(), display.value_or(QString()), role, *password,
                                      cohort.value_or(QString()));
    if (json)
        printJson(QJsonDocument(userJson(u, acc)));
    else
        printOut(QStringLiteral("created %1 '%2' (id %3)%4")
                     .arg(db::roleName(u.role), u.name)
                     .arg(u.id)
                     .arg(u.cohorts.isEmpty() ? QString() : QStringLiteral(" in cohort %1").arg(u.cohorts.join(QLatin1String(", ")))));
    return 0;
}

int userList(const CliContext& ctx, QStringList args)
{
    const bool json = takeFlag(args, QStringLiteral("--json"));
    if (!args.isEmpty()) return usageError(QStringLiteral("usage: microsim-cli [--db PATH] user list [--json]"));
    db::Database d(dbPathOf(ctx));
    db::AccountRepository acc(d);
    const auto users = acc.listUsers(db::User::localAdministrator());
    if (json) {
        QJsonArray a;
        for (const auto& u : users) a.append(userJson(u, acc));
        printJson(QJsonDocument(a));
        return 0;
    }
    QString text;
    for (const auto& u : users)
        text += QStringLiteral("%1  %2  %3%4%5\n")
                    .arg(u.name, -16)
                    .arg(db::roleName(u.role), -10)
                    .arg(u.displayName)
                    .arg(u.cohorts.isEmpty() ? QString() : QStringLiteral("  [%1]").arg(u.cohorts.join(QLatin1String(", "))))
                    .arg(u.active ? QString() : QStringLiteral("  (deactivated)"));
    printOut(text.isEmpty() ? QStringLiteral("no users") : text);
    return 0;
}

// passwd / activate / deactivate / export / delete NAME
int userOne(const CliContext& ctx, const QString& sub, QStringList args)
{
    const bool json = takeFlag(args, QStringLiteral("--json"));
    const bool fromStdin = takeFlag(args, QStringLiteral("--password-stdin"));
    const bool yes = takeFlag(args, QStringLiteral("--yes"));
    bool missing = false;
    const auto out = takeOption(args, QStringLiteral("--out"), &missing);
    if (missing || args.size() != 1)
        return usageError(QStringLiteral("usage: microsim-cli [--db PATH] user passwd NAME --password-stdin | activate NAME | "
                                         "deactivate NAME | export NAME [--out FILE] | delete NAME --yes"));
    db::Database d(dbPathOf(ctx));
    db::AccountRepository acc(d);
    const auto u = findByName(acc, args.first());
    if (!u) {
        printErr(QStringLiteral("there is no user '%1' in %2").arg(args.first(), d.path()));
        return 1;
    }
    const db::User admin = db::User::localAdministrator();
    if (sub == QLatin1String("passwd")) {
        if (!fromStdin) return usageError(QStringLiteral("give the new password on stdin with --password-stdin"));
        const auto password = readPasswordFromStdin();
        if (!password) return usageError(QStringLiteral("no password on stdin"));
        acc.resetPassword(admin, u->id, *password);
        printOut(QStringLiteral("password of '%1' changed; lockout cleared").arg(u->name));
    } else if (sub == QLatin1String("activate") || sub == QLatin1String("deactivate")) {
        acc.setActive(admin, u->id, sub == QLatin1String("activate"));
        printOut(QStringLiteral("'%1' %2d").arg(u->name, sub));
    } else if (sub == QLatin1String("export")) {
        const QByteArray doc = QJsonDocument(db::exportTraineeData(d, admin, u->id)).toJson(QJsonDocument::Indented);
        if (out) {
            QFile f(*out);
            if (!f.open(QIODevice::WriteOnly | QIODevice::NewOnly, QFileDevice::ReadOwner | QFileDevice::WriteOwner)) {
                printErr(QStringLiteral("cannot write %1: %2").arg(*out, f.errorString()));
                return 1;
            }
            f.write(doc);
        } else {
            printOut(QString::fromUtf8(doc));
        }
    } else if (sub == QLatin1String("delete")) {
        if (!yes) return usageError(QStringLiteral("deleting all data of '%1' cannot be undone: add --yes").arg(u->name));
        const db::DeletionReport r = db::deleteTraineeData(d, admin, u->id);
        if (json)
            printJson(QJsonDocument(QJsonObject{{"attempts", r.attempts}, {"events", r.events}, {"metrics", r.metrics},
                                                {"recording_chunks", r.recordingChunks}}));
        else
            printOut(QStringLiteral("deleted '%1': %2 attempts, %3 events").arg(u->name).arg(r.attempts).arg(r.events));
    }
    return 0;
}

int runUser(const CliContext& ctx)
{
    QStringList args = ctx.args;
    if (args.isEmpty()) return usageError(QStringLiteral("usage: microsim-cli [--db PATH] user add|list|passwd|activate|deactivate|export|delete ..."));
    const QString sub = args.takeFirst();
    try {
        if (sub == QLatin1String("add")) return userAdd(ctx, args);
        if (sub == QLatin1String("list")) return userList(ctx, args);
        for (const char* s : {"passwd", "activate", "deactivate", "export", "delete"})
            if (sub == QLatin1String(s)) return userOne(ctx, sub, args);
    } catch (const db::DbError& e) {
        printErr(e.message());
        return 1;
    }
    return usageError(QStringLiteral("unknown 'user' sub-command '%1' (add, list, passwd, activate, deactivate, export, delete)").arg(sub));
}

const CliRegistration reg{{"user", "manage accounts (add, list, passwd, activate, deactivate, export, delete)", &runUser}};

}  // namespace
}  // namespace microsim::cli
