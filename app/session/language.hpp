// The UI language: English (no translator) or Thai (the Linguist catalogue). Switching posts
// QEvent::LanguageChange, on which every widget retranslates itself on the current step.
#pragma once

#include <QObject>
#include <QStringList>

class QTranslator;

namespace cgstep {

class Language : public QObject {
    Q_OBJECT
public:
    static Language& instance();

    // The language codes lessons are written in, in menu order.
    static const QStringList& codes();
    // Each language's name in itself (never translated): "English", "ไทย".
    static QString nativeName(const QString& code);
    static bool isKnown(const QString& code) { return codes().contains(code); }

    QString current() const { return current_; }
    // Installs the Thai catalogue, or removes it for English (an empty catalogue sends no event).
    void set(const QString& code);
    // The other language: what Ctrl+L switches to.
    QString next() const;

signals:
    void changed(const QString& code);

private:
    Language() = default;
    QString current_ = QStringLiteral("en");
    QTranslator* thai_ = nullptr;
};

} // namespace cgstep
