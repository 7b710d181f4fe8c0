#pragma once
#include <QString>

class QCoreApplication;

namespace ui {

// Installs MicroSim's and Qt's own translations for `language` ("de", "es", ...;
// empty: the "ui/language" setting, else the system locale). Returns the language
// actually loaded, or an empty string when English (the source language) is used.
QString installTranslations(QCoreApplication& app, const QString& language = {});

}  // namespace ui
