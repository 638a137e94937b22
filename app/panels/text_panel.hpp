// The lesson text of the step, Markdown in the current language.
#pragma once

#include <QTextBrowser>

namespace cgstep {

class TextPanel : public QTextBrowser {
    Q_OBJECT
public:
    explicit TextPanel(QWidget* parent = nullptr);
    void setStepText(const QString& title, const QString& markdown);
    QString markdownShown() const { return markdown_; }

private:
    void padTables();
    QString markdown_;
};

} // namespace cgstep
