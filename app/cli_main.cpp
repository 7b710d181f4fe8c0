// microsim-cli: the headless face of MicroSim. Wiring only: every sub-command
// lives in app/cli/ and calls into simcore, curriculum and db.
#include "cli/cli_command.h"

#include <db/log_file.h>
#include <simcore/version.h>

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>

using namespace microsim::cli;

namespace {

void printHelp()
{
    QString text = QStringLiteral(
        "usage: microsim-cli [--db PATH] COMMAND [ARGS...]\n"
        "       microsim-cli --version [--json]\n\ncommands:\n");
    for (const auto& c : commands())
        text += QStringLiteral("  %1  %2\n").arg(QLatin1String(c.name), -10).arg(QLatin1String(c.summary));
    printOut(text);
}

}  // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("MicroSim"));
    QCoreApplication::setOrganizationName(QStringLiteral("MicroSim"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MICROSIM_VERSION_STRING));

    db::installLogFile();
    QStringList args = app.arguments().mid(1);
    CliContext ctx;
    bool missing = false;
    // Global options come before the command word.
    while (!args.isEmpty() && args.first().startsWith(QLatin1String("--"))) {
        const QString a = args.first();
        if (a == QLatin1String("--version")) {
            args.removeFirst();
            if (takeFlag(args, QStringLiteral("--json"))) {
                QJsonObject o{{"program", "microsim-cli"},
                              {"version", QStringLiteral(MICROSIM_VERSION_STRING)},
                              {"simcore_version", QString::fromUtf8(simcore::version().data(), qsizetype(simcore::version().size()))},
                              {"qt_version", QString::fromLatin1(qVersion())}};
                printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
            } else {
                printOut(QStringLiteral("microsim-cli %1 (simcore %2, Qt %3)")
                             .arg(QStringLiteral(MICROSIM_VERSION_STRING),
                                  QString::fromUtf8(simcore::version().data(), qsizetype(simcore::version().size())),
                                  QString::fromLatin1(qVersion())));
            }
            return 0;
        }
        if (a == QLatin1String("--help") || a == QLatin1String("-h")) {
            printHelp();
            return 0;
        }
        if (a == QLatin1String("--db") || a.startsWith(QLatin1String("--db="))) {
            ctx.dbPath = takeOption(args, QStringLiteral("--db"), &missing);
            if (missing) return usageError(QStringLiteral("--db needs a PATH"));
            continue;
        }
        return usageError(QStringLiteral("unknown option %1 (see microsim-cli --help)").arg(a));
    }
    if (args.isEmpty()) {
        printHelp();
        return 2;
    }
    const QString name = args.takeFirst();
    const CliCommand* cmd = findCommand(name);
    if (!cmd) return usageError(QStringLiteral("unknown command '%1' (see microsim-cli --help)").arg(name));
    ctx.args = args;
    return cmd->run(ctx);
}
