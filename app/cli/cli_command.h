#pragma once
// Sub-commands of microsim-cli. Each command lives in its own file in app/cli/
// and registers itself with a static CliRegistration, so adding a command never
// touches another command's file.
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace microsim::cli {

struct CliContext {
    QStringList args;               // arguments after the command name
    std::optional<QString> dbPath;  // global --db PATH, when given before the command
};

struct CliCommand {
    const char* name;     // first word on the command line, e.g. "scene", "bench"
    const char* summary;  // one line for --help
    int (*run)(const CliContext& ctx);  // exit code: 0 ok, 1 failure, 2 bad arguments
};

const std::vector<CliCommand>& commands();
const CliCommand* findCommand(const QString& name);

struct CliRegistration {
    explicit CliRegistration(CliCommand c);
};

// Helpers shared by the commands: stdout/stderr output, and the error convention
// (message on stderr, exit code 2 for bad arguments or input).
void printOut(const QString& text);
void printErr(const QString& text);
int usageError(const QString& message);

// Removes a flag from args; returns whether it was present.
bool takeFlag(QStringList& args, const QString& flag);
// Removes "--opt VALUE" (or "--opt=VALUE") from args; nullopt when absent.
// Sets *missingValue when the option is present without a value.
std::optional<QString> takeOption(QStringList& args, const QString& option, bool* missingValue = nullptr);

}  // namespace microsim::cli
