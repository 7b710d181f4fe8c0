#include "login_dialog.h"

#include <db/account_repository.h>
#include <db/database.h>

#include <QDateTime>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace ui {

LoginDialog::LoginDialog(db::AccountRepository& accounts, QWidget* parent) : QDialog(parent), accounts_(accounts)
{
    setObjectName(QStringLiteral("loginDialog"));
    setWindowTitle(tr("MicroSim — Sign in"));
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("loginName"));
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("loginPassword"));
    password_->setEchoMode(QLineEdit::Password);
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("loginMessage"));
    message_->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("User name"), name_);
    form->addRow(tr("Password"), password_);

    auto* buttons = new QDialogButtonBox(this);
    login_ = buttons->addButton(tr("Sign in"), QDialogButtonBox::AcceptRole);
    login_->setObjectName(QStringLiteral("loginButton"));
    login_->setDefault(true);
    auto* cancel = buttons->addButton(QDialogButtonBox::Cancel);
    cancel->setText(tr("Quit"));
    connect(login_, &QPushButton::clicked, this, &LoginDialog::tryLogin);
    connect(cancel, &QPushButton::clicked, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    auto* title = new QLabel(tr("Sign in to practise or review microvascular anastomosis."), this);
    title->setWordWrap(true);
    layout->addWidget(title);
    layout->addLayout(form);
    layout->addWidget(message_);
    layout->addWidget(buttons);
}

void LoginDialog::tryLogin()
{
    if (name_->text().trimmed().isEmpty()) {
        message_->setText(tr("Enter your user name."));
        return;
    }
    db::LoginResult result;
    try {
        result = accounts_.login(name_->text(), password_->text());
    } catch (const db::DbError& e) {
        message_->setText(tr("The database could not be read: %1").arg(e.message()));
        return;
    }
    password_->clear();
    if (result.status == db::LoginStatus::Ok) {
        user_ = result.user;
        accept();
        return;
    }
    message_->setText(messageFor(result));
    password_->setFocus();
}

QString LoginDialog::messageFor(const db::LoginResult& result)
{
    switch (result.status) {
    case db::LoginStatus::Ok:
        return {};
    case db::LoginStatus::BadCredentials:
        return tr("Unknown user name or wrong password.");
    case db::LoginStatus::LockedOut: {
        const qint64 seconds = std::max<qint64>(1, QDateTime::currentDateTimeUtc().secsTo(result.lockedUntil));
        return tr("Too many failed attempts. Try again in %n second(s).", nullptr, int(seconds));
    }
    case db::LoginStatus::Deactivated:
        return tr("This account has been deactivated. Ask an administrator.");
    }
    return {};
}

}  // namespace ui
