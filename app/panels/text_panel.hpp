// The lesson text of the step: Markdown in the current language, typeset (formulas with
// matrices drawn as matrices, short formulas kept whole), and fitted to the pane: when the step's
// text would need a scroll, it is set a little smaller until it does not.
#pragma once

#include <QImage>
#include <QTextBrowser>

#include <vector>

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
    // About the height the text needs at `width` at its base size (lines and their count both
    // go with the text size).
    int naturalHeight(int width) const { return static_cast<int>(contentHeight(width) / (scale_ * scale_)); }
    int formulaCount() const { return formulas_; }
    // Whether every formula's picture fits the text's width.
    bool formulasFit() const;

    QVariant loadResource(int type, const QUrl& name) override;

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    void render(const QFont& f);
    static void padTables(QTextDocument* doc);
    static void alignImages(QTextDocument* doc);
    void fitText();
    QString markdown_;
    QFont base_;
    bool hasBase_ = false, fitting_ = false;
    double scale_ = 1;
    int formulas_ = 0;
    QSize renderedSize_; // the viewport the text was fitted to
    std::vector<QImage> images_;
};

} // namespace cgstep
