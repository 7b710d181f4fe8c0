#pragma once
// Runs a built MicroSim executable and captures its output, for tests that use
// the programs exactly as scripts do.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtDebug>
#include <QString>
#include <QStringList>

struct CliResult {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

inline CliResult runProgram(const QString& program, const QStringList& args, const QByteArray& input = {},
                            const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(), int timeoutMs = 600000)
{
    // The default is generous: a run of a few simulated seconds took over 120 s on a
    // shared 2-core machine under load 11; ctest's per-test timeout still bounds a hang.
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(MICROSIM_BIN_DIR "/") + program, args);
    CliResult r;
    if (!p.waitForStarted()) return r;
    if (!input.isEmpty()) p.write(input);
    p.closeWriteChannel();
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.err = QByteArrayLiteral("timed out after ") + QByteArray::number(timeoutMs / 1000) + " s";
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

inline CliResult runCli(const QStringList& args, const QByteArray& input = {})
{
    return runProgram(QStringLiteral("microsim-cli"), args, input);
}

// The JSON object a command printed on stdout (empty, with a warning naming what
// came instead, when it printed none).
inline QJsonObject parseJson(const CliResult& r)
{
    QJsonParseError e{};
    const QJsonDocument d = QJsonDocument::fromJson(r.out, &e);
    if (e.error != QJsonParseError::NoError) qWarning() << "not JSON:" << r.out.left(400) << r.err;
    return d.object();
}
