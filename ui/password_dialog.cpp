#include "password_dialog.h"

#include <db/account_repository.h>
#include <db/errors.h>

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace ui {

PasswordDialog::PasswordDialog(Mode mode, const QString& userName, Apply apply, QWidget* parent)
    : QDialog(parent), mode_(mode), apply_(std::move(apply))
{
    setObjectName(QStringLiteral("passwordDialog"));
    setWindowTitle(mode == Mode::Change ? tr("Change password") : tr("Reset password of %1").arg(userName));
    auto secret = [this](const char* name) {
        auto* e = new QLineEdit(this);
        e->setObjectName(QLatin1String(name));
        e->setEchoMode(QLineEdit::Password);
        return e;
    };
    auto* form = new QFormLayout;
    if (mode == Mode::Change) {
        current_ = secret("passwordCurrent");
        form->addRow(tr("Current password"), current_);
    }
    new_ = secret("passwordNew");
    repeat_ = secret("passwordRepeat");
    form->addRow(tr("New password"), new_);
    form->addRow(tr("Repeat new password"), repeat_);
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("passwordMessage"));
    message_->setWordWrap(true);

    auto* buttons = new QDialogButtonBox(this);
    auto* ok = buttons->addButton(mode == Mode::Change ? tr("Change password") : tr("Set password"),
                                  QDialogButtonBox::AcceptRole);
    ok->setObjectName(QStringLiteral("passwordOk"));
    ok->setDefault(true);
    buttons->addButton(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
    connect(ok, &QPushButton::clicked, this, &PasswordDialog::submit);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(mode == Mode::Change
                                 ? tr("Signed in as %1.").arg(userName)
                                 : tr("The new password replaces the old one at once and clears a lockout."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(message_);
    layout->addWidget(buttons);
}

void PasswordDialog::submit()
{
    const QString current = current_ ? current_->text() : QString();
    const QString fresh = new_->text();
    const QString repeated = repeat_->text();
    // Typed passwords leave the screen after every try.
    for (QLineEdit* e : {current_, new_, repeat_})
        if (e) e->clear();
    if (fresh.size() < db::kMinPasswordLength) {
        message_->setText(tr("The password needs at least %n characters.", nullptr, db::kMinPasswordLength));
        return;
    }
    if (fresh != repeated) {
        message_->setText(tr("The two new passwords differ."));
        return;
    }
    try {
        apply_(current, fresh);
    } catch (const db::AccessDenied& e) {
        message_->setText(mode_ == Mode::Change ? tr("The current password is wrong.")
                                                : tr("The password could not be set: %1").arg(e.message()));
        return;
    } catch (const db::DbError& e) {
        message_->setText(tr("The password could not be set: %1").arg(e.message()));
        return;
    }
    accept();
}

}  // namespace ui
