#include "new_account_dialog.h"

#include "accounts_dialog.h"

#include <db/account_repository.h>
#include <db/errors.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace ui {

NewAccountDialog::NewAccountDialog(db::Database& db, const db::User& admin, QWidget* parent)
    : QDialog(parent), db_(db), admin_(admin)
{
    setObjectName(QStringLiteral("newAccountDialog"));
    setWindowTitle(tr("New account"));
    auto edit = [this](const char* name, bool secret) {
        auto* e = new QLineEdit(this);
        e->setObjectName(QLatin1String(name));
        if (secret) e->setEchoMode(QLineEdit::Password);
        return e;
    };
    name_ = edit("newAccountName", false);
    displayName_ = edit("newAccountDisplayName", false);
    password_ = edit("newAccountPassword", true);
    repeat_ = edit("newAccountRepeat", true);
    role_ = new QComboBox(this);
    role_->setObjectName(QStringLiteral("newAccountRole"));
    for (db::Role r : {db::Role::Trainee, db::Role::Supervisor, db::Role::Admin})
        role_->addItem(AccountsDialog::roleLabel(r), int(r));
    cohort_ = new QComboBox(this);
    cohort_->setObjectName(QStringLiteral("newAccountCohort"));
    cohort_->setEditable(true);
    cohort_->addItem(QString());
    try {
        cohort_->addItems(db::AccountRepository(db_).cohorts(admin_));
    } catch (const db::DbError&) {
        // The list is a convenience; typing a cohort name still works.
    }
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("newAccountMessage"));
    message_->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("User name"), name_);
    form->addRow(tr("Display name"), displayName_);
    form->addRow(tr("Role"), role_);
    form->addRow(tr("Cohort (new names are created)"), cohort_);
    form->addRow(tr("Password"), password_);
    form->addRow(tr("Repeat password"), repeat_);

    auto* buttons = new QDialogButtonBox(this);
    auto* ok = buttons->addButton(tr("Create account"), QDialogButtonBox::AcceptRole);
    ok->setObjectName(QStringLiteral("newAccountCreate"));
    ok->setDefault(true);
    buttons->addButton(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
    connect(ok, &QPushButton::clicked, this, &NewAccountDialog::create);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(message_);
    layout->addWidget(buttons);
}

void NewAccountDialog::create()
{
    const QString password = password_->text();
    const QString repeated = repeat_->text();
    password_->clear();
    repeat_->clear();
    if (name_->text().trimmed().isEmpty()) {
        message_->setText(tr("Enter a user name."));
        return;
    }
    if (password.size() < db::kMinPasswordLength) {
        message_->setText(tr("The password needs at least %n characters.", nullptr, db::kMinPasswordLength));
        return;
    }
    if (password != repeated) {
        message_->setText(tr("The two passwords differ."));
        return;
    }
    try {
        db::AccountRepository(db_).createUser(admin_, name_->text(), displayName_->text(),
                                              db::Role(role_->currentData().toInt()), password,
                                              cohort_->currentText().trimmed());
    } catch (const db::DbError& e) {
        message_->setText(tr("The account could not be created: %1").arg(e.message()));
        return;
    }
    accept();
}

}  // namespace ui
