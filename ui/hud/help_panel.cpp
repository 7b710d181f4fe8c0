#include "help_panel.h"

#include <ui/viewport/instrument_input.h>

#include <QLabel>
#include <QVBoxLayout>

namespace ui {

HelpPanel::HelpPanel(QWidget* parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("helpPanel"));
    setFrameShape(QFrame::StyledPanel);
    auto* title = new QLabel(tr("<b>Controls</b>"), this);
    QString rows;
    for (const auto& [keys, action] : InstrumentInput::bindings())
        rows += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(keys.toHtmlEscaped(), action.toHtmlEscaped());
    auto* table = new QLabel(QStringLiteral("<table cellspacing=4>%1</table>").arg(rows), this);
    table->setObjectName(QStringLiteral("helpBindings"));
    table->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title);
    layout->addWidget(table);
    layout->addStretch(1);
    setMaximumWidth(340);
}

}  // namespace ui
