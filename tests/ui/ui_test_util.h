#pragma once
// Shared helpers for the dialog and window tests: a small account database,
// children by object name, and answering modal dialogs that exec() would block on.
#include <db/account_repository.h>
#include <db/database.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <memory>

namespace uitest {

inline const QString kAdminPassword = QStringLiteral("chief-pass-1");
inline const QString kTraineePassword = QStringLiteral("resident-pass-1");

struct Accounts {
    db::User admin, trainee;
};

// Copies a database holding admin "chief" and trainee "resident1" (cohort A) to
// `path`, built once per process: every Argon2id hash costs ~0.5 s.
inline Accounts accountsCopy(const QString& path)
{
    static QTemporaryDir dir;
    static QString golden;
    static Accounts a;
    if (golden.isEmpty()) {
        golden = dir.filePath(QStringLiteral("golden.sqlite"));
        db::Database d(golden);
        db::AccountRepository acc(d);
        a.admin = acc.createUser(QStringLiteral("chief"), QStringLiteral("Dr. Chief"), db::Role::Admin, kAdminPassword);
        a.trainee = acc.createUser(a.admin, QStringLiteral("resident1"), QStringLiteral("Ana Resident"), db::Role::Trainee,
                                   kTraineePassword, QStringLiteral("A"));
    }  // closing the last connection folds the WAL into the file
    QFile::copy(golden, path);
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return a;
}

template <typename T>
T* child(QObject& parent, const char* name)
{
    T* c = parent.findChild<T*>(QLatin1String(name));
    if (!c) qFatal("no child %s", name);
    return c;
}

// Runs `fn` on the next modal dialog of type T (with that object name, when
// given) as soon as it is shown: the way to drive a dialog opened by exec().
// Gives up silently after `timeoutMs`; the test's own checks then fail.
template <typename T>
void whenModal(std::function<void(T*)> fn, const char* objectName = nullptr, int timeoutMs = 20000)
{
    auto* timer = new QTimer(qApp);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    const QString name = objectName ? QString::fromLatin1(objectName) : QString();
    QObject::connect(timer, &QTimer::timeout, timer, [timer, clock, name, fn, timeoutMs] {
        T* d = qobject_cast<T*>(QApplication::activeModalWidget());
        if (d && d->isVisible() && (name.isEmpty() || d->objectName() == name)) {
            timer->stop();
            timer->deleteLater();
            fn(d);
        } else if (clock->elapsed() > timeoutMs) {
            timer->stop();
            timer->deleteLater();
        }
    });
    timer->start(10);
}

}  // namespace uitest
