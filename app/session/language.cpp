#include "session/language.hpp"

#include <QCoreApplication>
#include <QTranslator>

namespace cgstep {

Language& Language::instance()
{
    static Language* lang = new Language; // lives as long as the process
    return *lang;
}

const QStringList& Language::codes()
{
    static const QStringList all = {QStringLiteral("en"), QStringLiteral("th")};
    return all;
}

QString Language::nativeName(const QString& code)
{
    if (code == QLatin1String("th")) return QStringLiteral("ไทย");
    return QStringLiteral("English");
}

QString Language::next() const
{
    const int i = codes().indexOf(current_);
    return codes().at((i + 1) % codes().size());
}

void Language::set(const QString& code)
{
    if (!isKnown(code) || code == current_) return;
    if (!thai_) {
        thai_ = new QTranslator(this);
        if (!thai_->load(QStringLiteral(":/i18n/cgstep_th.qm")))
            qWarning("cgstep: the Thai catalogue :/i18n/cgstep_th.qm is missing");
    }
    if (code == QLatin1String("th"))
        QCoreApplication::installTranslator(thai_);
    else
        QCoreApplication::removeTranslator(thai_);
    current_ = code;
    emit changed(code);
}

} // namespace cgstep
