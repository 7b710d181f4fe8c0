#include "translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace ui {

QString installTranslations(QCoreApplication& app, const QString& language)
{
    QString lang = language;
    if (lang.isEmpty()) lang = QSettings().value(QStringLiteral("ui/language")).toString();
    const QLocale locale = lang.isEmpty() ? QLocale::system() : QLocale(lang);

    auto* own = new QTranslator(&app);
    // .qm files are compiled in under :/i18n by microsim_attach_translations().
    if (!own->load(locale, QStringLiteral("microsim"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
        delete own;
        return {};
    }
    app.installTranslator(own);
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    else
        delete qt;
    return locale.name().section('_', 0, 0);
}

}  // namespace ui
