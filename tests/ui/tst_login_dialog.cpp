// The sign-in and first-start dialogs driven as a user would: typing and clicking.
#include <db/account_repository.h>
#include <db/database.h>
#include <ui/login_dialog.h>
#include <ui/setup_dialog.h>

#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

class TstLoginDialog : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void setupCreatesAdministrator();
    void setupRefusesShortOrMismatchedPasswords();
    void loginAcceptsValidCredentials();
    void loginRefusesWrongPassword();

private:
    std::unique_ptr<QTemporaryDir> dir_;
    std::unique_ptr<db::Database> db_;
};

void TstLoginDialog::init()
{
    dir_ = std::make_unique<QTemporaryDir>();
    db_ = std::make_unique<db::Database>(dir_->filePath(QStringLiteral("t.sqlite")));
}

void TstLoginDialog::cleanup()
{
    db_.reset();
    dir_.reset();
}

template <typename T>
T* child(QWidget& w, const char* name)
{
    T* c = w.findChild<T*>(QLatin1String(name));
    if (!c) qFatal("no child %s", name);
    return c;
}

void TstLoginDialog::setupCreatesAdministrator()
{
    db::AccountRepository accounts(*db_);
    QCOMPARE(accounts.userCount(), 0);
    ui::SetupDialog dlg(accounts);
    dlg.show();
    QTest::keyClicks(child<QLineEdit>(dlg, "setupName"), QStringLiteral("chief"));
    QTest::keyClicks(child<QLineEdit>(dlg, "setupDisplayName"), QStringLiteral("Dr. Chief"));
    QTest::keyClicks(child<QLineEdit>(dlg, "setupPassword"), QStringLiteral("correct horse battery"));
    QTest::keyClicks(child<QLineEdit>(dlg, "setupConfirm"), QStringLiteral("correct horse battery"));
    QTest::mouseClick(child<QPushButton>(dlg, "setupCreate"), Qt::LeftButton);
    QCOMPARE(dlg.result(), int(QDialog::Accepted));
    QCOMPARE(accounts.userCount(), 1);
    const auto u = accounts.authenticate(QStringLiteral("chief"), QStringLiteral("correct horse battery"));
    QVERIFY(u.has_value());
    QCOMPARE(u->role, db::Role::Admin);
    QCOMPARE(u->displayName, QStringLiteral("Dr. Chief"));
}

void TstLoginDialog::setupRefusesShortOrMismatchedPasswords()
{
    db::AccountRepository accounts(*db_);
    ui::SetupDialog dlg(accounts);
    dlg.show();
    QTest::keyClicks(child<QLineEdit>(dlg, "setupName"), QStringLiteral("chief"));
    QTest::keyClicks(child<QLineEdit>(dlg, "setupPassword"), QStringLiteral("short"));
    QTest::keyClicks(child<QLineEdit>(dlg, "setupConfirm"), QStringLiteral("short"));
    QTest::mouseClick(child<QPushButton>(dlg, "setupCreate"), Qt::LeftButton);
    QVERIFY(dlg.isVisible());
    QVERIFY(!child<QLabel>(dlg, "setupMessage")->text().isEmpty());
    child<QLineEdit>(dlg, "setupPassword")->setText(QStringLiteral("long enough password"));
    child<QLineEdit>(dlg, "setupConfirm")->setText(QStringLiteral("long enough passw0rd"));
    QTest::mouseClick(child<QPushButton>(dlg, "setupCreate"), Qt::LeftButton);
    QVERIFY(dlg.isVisible());
    QCOMPARE(accounts.userCount(), 0);
}

void TstLoginDialog::loginAcceptsValidCredentials()
{
    db::AccountRepository accounts(*db_);
    const db::User admin = accounts.createUser(QStringLiteral("chief"), {}, db::Role::Admin, QStringLiteral("admin-passphrase"));
    accounts.createUser(admin, QStringLiteral("resident1"), QStringLiteral("Ana Resident"), db::Role::Trainee,
                        QStringLiteral("s3cret-passphrase"));
    ui::LoginDialog dlg(accounts);
    dlg.show();
    QTest::keyClicks(child<QLineEdit>(dlg, "loginName"), QStringLiteral("resident1"));
    QTest::keyClicks(child<QLineEdit>(dlg, "loginPassword"), QStringLiteral("s3cret-passphrase"));
    QTest::mouseClick(child<QPushButton>(dlg, "loginButton"), Qt::LeftButton);
    QCOMPARE(dlg.result(), int(QDialog::Accepted));
    QVERIFY(dlg.user().has_value());
    QCOMPARE(dlg.user()->name, QStringLiteral("resident1"));
    QCOMPARE(dlg.user()->role, db::Role::Trainee);
}

void TstLoginDialog::loginRefusesWrongPassword()
{
    db::AccountRepository accounts(*db_);
    const db::User admin = accounts.createUser(QStringLiteral("chief"), {}, db::Role::Admin, QStringLiteral("admin-passphrase"));
    accounts.createUser(admin, QStringLiteral("resident1"), {}, db::Role::Trainee, QStringLiteral("s3cret-passphrase"));
    ui::LoginDialog dlg(accounts);
    dlg.show();
    QTest::keyClicks(child<QLineEdit>(dlg, "loginName"), QStringLiteral("resident1"));
    QTest::keyClicks(child<QLineEdit>(dlg, "loginPassword"), QStringLiteral("wrong"));
    QTest::keyClick(child<QLineEdit>(dlg, "loginPassword"), Qt::Key_Return);
    QVERIFY(dlg.isVisible());
    QVERIFY(!dlg.user().has_value());
    QVERIFY(!child<QLabel>(dlg, "loginMessage")->text().isEmpty());
    QVERIFY(child<QLineEdit>(dlg, "loginPassword")->text().isEmpty());  // never left on screen
}

QTEST_MAIN(TstLoginDialog)
#include "tst_login_dialog.moc"
