#include "setup_dialog.h"

#include <db/account_repository.h>
#include <db/database.h>

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace ui {

SetupDialog::SetupDialog(db::AccountRepository& accounts, QWidget* parent) : QDialog(parent), accounts_(accounts)
{
    setObjectName(QStringLiteral("setupDialog"));
    setWindowTitle(tr("MicroSim — First start"));
    auto make = [this](const char* name, bool secret) {
        auto* e = new QLineEdit(this);
        e->setObjectName(QLatin1String(name));
        if (secret) e->setEchoMode(QLineEdit::Password);
        return e;
    };
    name_ = make("setupName", false);
    displayName_ = make("setupDisplayName", false);
    password_ = make("setupPassword", true);
    confirm_ = make("setupConfirm", true);
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("setupMessage"));
    message_->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Administrator user name"), name_);
    form->addRow(tr("Display name"), displayName_);
    form->addRow(tr("Password"), password_);
    form->addRow(tr("Repeat password"), confirm_);

    auto* buttons = new QDialogButtonBox(this);
    auto* ok = buttons->addButton(tr("Create administrator"), QDialogButtonBox::AcceptRole);
    ok->setObjectName(QStringLiteral("setupCreate"));
    ok->setDefault(true);
    auto* cancel = buttons->addButton(QDialogButtonBox::Cancel);
    cancel->setText(tr("Quit"));
    connect(ok, &QPushButton::clicked, this, &SetupDialog::create);
    connect(cancel, &QPushButton::clicked, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("This workstation has no accounts yet. Create the administrator, "
                                "who then adds supervisors and trainees."), this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(message_);
    layout->addWidget(buttons);
}

void SetupDialog::create()
{
    if (name_->text().trimmed().isEmpty()) {
        message_->setText(tr("Enter a user name."));
        return;
    }
    if (password_->text().size() < db::kMinPasswordLength) {
        message_->setText(tr("The password needs at least %n characters.", nullptr, db::kMinPasswordLength));
        return;
    }
    if (password_->text() != confirm_->text()) {
        message_->setText(tr("The two passwords differ."));
        return;
    }
    try {
        accounts_.createUser(name_->text(), displayName_->text(), db::Role::Admin, password_->text());
    } catch (const db::DbError& e) {
        message_->setText(tr("The account could not be created: %1").arg(e.message()));
        return;
    }
    accept();
}

}  // namespace ui
