#include "accounts_dialog.h"

#include "new_account_dialog.h"
#include "password_dialog.h"

#include <db/account_repository.h>
#include <db/errors.h>

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace ui {

QString AccountsDialog::roleLabel(db::Role role)
{
    switch (role) {
    case db::Role::Trainee:
        return tr("Trainee");
    case db::Role::Supervisor:
        return tr("Supervisor");
    case db::Role::Admin:
        return tr("Administrator");
    }
    return {};
}

AccountsDialog::AccountsDialog(db::Database& db, const db::User& admin, QWidget* parent)
    : QDialog(parent), db_(db), admin_(admin)
{
    setObjectName(QStringLiteral("accountsDialog"));
    setWindowTitle(tr("Accounts"));
    table_ = new QTableWidget(0, 5, this);
    table_->setObjectName(QStringLiteral("accountTable"));
    table_->setHorizontalHeaderLabels({tr("User name"), tr("Display name"), tr("Role"), tr("Cohorts"), tr("Status")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    connect(table_, &QTableWidget::itemSelectionChanged, this, &AccountsDialog::updateButtons);

    add_ = new QPushButton(tr("New account…"), this);
    add_->setObjectName(QStringLiteral("accountAdd"));
    reset_ = new QPushButton(tr("Reset password…"), this);
    reset_->setObjectName(QStringLiteral("accountResetPassword"));
    toggle_ = new QPushButton(tr("Deactivate"), this);
    toggle_->setObjectName(QStringLiteral("accountToggleActive"));
    connect(add_, &QPushButton::clicked, this, &AccountsDialog::addAccount);
    connect(reset_, &QPushButton::clicked, this, &AccountsDialog::resetPassword);
    connect(toggle_, &QPushButton::clicked, this, &AccountsDialog::toggleActive);
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("accountMessage"));
    message_->setWordWrap(true);

    auto* row = new QHBoxLayout;
    row->addWidget(add_);
    row->addWidget(reset_);
    row->addWidget(toggle_);
    row->addStretch(1);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    close->button(QDialogButtonBox::Close)->setText(tr("Close"));
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::accept);

    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Deactivated accounts cannot sign in; their records are kept."), this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    layout->addWidget(table_, 1);
    layout->addLayout(row);
    layout->addWidget(message_);
    layout->addWidget(close);
    resize(720, 420);
    reload();
}

void AccountsDialog::reload()
{
    const QString keep = selected() ? selected()->name : QString();
    try {
        users_ = db::AccountRepository(db_).listUsers(admin_);
    } catch (const db::DbError& e) {
        users_.clear();
        report(tr("The accounts could not be read: %1").arg(e.message()));
    }
    table_->setRowCount(int(users_.size()));
    for (int i = 0; i < int(users_.size()); ++i) {
        const db::User& u = users_[std::size_t(i)];
        const QStringList cells{u.name, u.displayName, roleLabel(u.role), u.cohorts.join(QStringLiteral(", ")),
                                u.active ? tr("active") : tr("deactivated")};
        for (int c = 0; c < cells.size(); ++c) table_->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
    table_->resizeColumnsToContents();
    if (!keep.isEmpty()) select(keep);
    updateButtons();
}

bool AccountsDialog::select(const QString& name)
{
    for (int i = 0; i < int(users_.size()); ++i)
        if (users_[std::size_t(i)].name == name) {
            table_->selectRow(i);
            return true;
        }
    return false;
}

const db::User* AccountsDialog::selected() const
{
    const QList<QTableWidgetItem*> items = table_->selectedItems();
    if (items.isEmpty()) return nullptr;
    const int row = items.first()->row();
    return row >= 0 && row < int(users_.size()) ? &users_[std::size_t(row)] : nullptr;
}

void AccountsDialog::updateButtons()
{
    const db::User* u = selected();
    reset_->setEnabled(u != nullptr);
    toggle_->setEnabled(u != nullptr && u->id != admin_.id);  // no locking oneself out
    toggle_->setText(u && !u->active ? tr("Reactivate") : tr("Deactivate"));
}

void AccountsDialog::report(const QString& message) { message_->setText(message); }

void AccountsDialog::addAccount()
{
    NewAccountDialog dlg(db_, admin_, this);
    if (dlg.exec() != QDialog::Accepted) return;
    reload();
    report(tr("The account was created."));
}

void AccountsDialog::resetPassword()
{
    const db::User* u = selected();
    if (!u) return;
    const qint64 id = u->id;
    const QString name = u->name;
    PasswordDialog dlg(PasswordDialog::Mode::Reset, name,
                       [this, id](const QString&, const QString& fresh) {
                           db::AccountRepository(db_).resetPassword(admin_, id, fresh);
                       },
                       this);
    if (dlg.exec() == QDialog::Accepted) report(tr("The password of %1 was reset.").arg(name));
}

void AccountsDialog::toggleActive()
{
    const db::User* u = selected();
    if (!u) return;
    const bool activate = !u->active;
    const QString name = u->name;
    try {
        db::AccountRepository(db_).setActive(admin_, u->id, activate);
    } catch (const db::DbError& e) {
        report(tr("The account could not be changed: %1").arg(e.message()));
        return;
    }
    reload();
    report(activate ? tr("%1 can sign in again.").arg(name) : tr("%1 was deactivated; the records are kept.").arg(name));
}

}  // namespace ui
