// `microsim-cli [--db PATH] attempts list [--user NAME] [--json]`: recorded
// attempts, oldest first. Marks stale `running` attempts `interrupted` first.
#include "cli_command.h"

#include <db/account_repository.h>
#include <db/attempt_repository.h>
#include <db/database.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace microsim::cli {
namespace {

QJsonValue orNull(const QString& s) { return s.isEmpty() ? QJsonValue() : QJsonValue(s); }

int attemptsList(const CliContext& ctx, QStringList args)
{
    const char* usage = "usage: microsim-cli [--db PATH] attempts list [--user NAME] [--json]";
    bool missing = false;
    const bool json = takeFlag(args, QStringLiteral("--json"));
    const auto userName = takeOption(args, QStringLiteral("--user"), &missing);
    if (missing || !args.isEmpty()) return usageError(QString::fromLatin1(usage));
    db::Database d(ctx.dbPath.value_or(db::Database::defaultPath()));
    db::sweepInterruptedAttempts(d);
    const db::User admin = db::User::localAdministrator();
    std::optional<qint64> userId;
    if (userName) {
        const auto u = db::AccountRepository(d).findUser(admin, *userName);
        if (!u) {
            printErr(QStringLiteral("there is no user '%1' in %2").arg(*userName, d.path()));
            return 1;
        }
        userId = u->id;
    }
    const auto list = db::AttemptRepository(d).list(admin, userId);
    if (json) {
        QJsonArray a;
        for (const auto& s : list)
            a.append(QJsonObject{{"id", s.id},
                                 {"user", s.userName},
                                 {"lesson", orNull(s.lessonId)},
                                 {"lesson_version", s.lessonId.isEmpty() ? QJsonValue() : QJsonValue(s.lessonVersion)},
                                 {"scene", orNull(s.sceneName)},
                                 {"state", db::stateName(s.state)},
                                 {"score", s.score ? QJsonValue(*s.score) : QJsonValue()},
                                 {"passed", s.passed ? QJsonValue(*s.passed) : QJsonValue()},
                                 {"valid", s.valid},
                                 {"invalid_reasons", QJsonArray::fromStringList(s.invalidReasons)},
                                 {"events", s.eventCount},
                                 {"started_at", s.startedAt},
                                 {"ended_at", orNull(s.endedAt)}});
        printOut(QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Indented)));
        return 0;
    }
    QString text;
    for (const auto& s : list)
        text += QStringLiteral("%1  %2  %3  %4  %5  score %6  %7 events\n")
                    .arg(s.id, 5)
                    .arg(s.startedAt, s.userName, s.lessonId.isEmpty() ? s.sceneName : s.lessonId, db::stateName(s.state))
                    .arg(s.score ? QString::number(*s.score) : QStringLiteral("-"))
                    .arg(s.eventCount);
    printOut(text.isEmpty() ? QStringLiteral("no attempts") : text);
    return 0;
}

int runAttempts(const CliContext& ctx)
{
    QStringList args = ctx.args;
    if (args.isEmpty()) return usageError(QStringLiteral("usage: microsim-cli [--db PATH] attempts list [--user NAME] [--json]"));
    const QString sub = args.takeFirst();
    try {
        if (sub == QLatin1String("list")) return attemptsList(ctx, args);
    } catch (const db::DbError& e) {
        printErr(e.message());
        return 1;
    }
    return usageError(QStringLiteral("unknown 'attempts' sub-command '%1' (list)").arg(sub));
}

const CliRegistration reg{{"attempts", "list recorded attempts (list)", &runAttempts}};

}  // namespace
}  // namespace microsim::cli
