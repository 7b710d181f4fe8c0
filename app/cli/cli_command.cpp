#include "cli_command.h"

#include <QTextStream>

#include <cstdio>

namespace microsim::cli {

namespace {
std::vector<CliCommand>& registry()
{
    static std::vector<CliCommand> r;
    return r;
}
}  // namespace

const std::vector<CliCommand>& commands() { return registry(); }

const CliCommand* findCommand(const QString& name)
{
    for (const auto& c : registry())
        if (name == QLatin1String(c.name)) return &c;
    return nullptr;
}

CliRegistration::CliRegistration(CliCommand c) { registry().push_back(c); }

void printOut(const QString& text)
{
    QTextStream out(stdout);
    out << text;
    if (!text.endsWith('\n')) out << '\n';
}

void printErr(const QString& text)
{
    QTextStream err(stderr);
    err << "microsim-cli: " << text;
    if (!text.endsWith('\n')) err << '\n';
}

int usageError(const QString& message)
{
    printErr(message);
    return 2;
}

bool takeFlag(QStringList& args, const QString& flag)
{
    const auto n = args.removeAll(flag);
    return n > 0;
}

std::optional<QString> takeOption(QStringList& args, const QString& option, bool* missingValue)
{
    if (missingValue) *missingValue = false;
    for (qsizetype i = 0; i < args.size(); ++i) {
        if (args[i] == option) {
            if (i + 1 >= args.size()) {
                if (missingValue) *missingValue = true;
                args.removeAt(i);
                return std::nullopt;
            }
            QString v = args[i + 1];
            args.remove(i, 2);
            return v;
        }
        if (args[i].startsWith(option + '=')) {
            QString v = args[i].mid(option.size() + 1);
            args.removeAt(i);
            return v;
        }
    }
    return std::nullopt;
}

}  // namespace microsim::cli
