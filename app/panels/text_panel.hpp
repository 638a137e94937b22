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
    // The height the text needs at `width`, margins included.
    int contentHeight(int width) const;
    // The text size to start from (the window's, or the presentation layout's); the panel
    // goes down from it, a little at a time, until the step's text fits without a scroll.
    void setBaseFont(const QFont& f);
    double fitScale() const { return scale_; }

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    void padTables();
    void fitText();
    QString markdown_;
    QFont base_;
    bool hasBase_ = false, fitting_ = false;
    double scale_ = 1;
};

} // namespace cgstep
