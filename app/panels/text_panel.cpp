#include "panels/text_panel.hpp"

#include <QTextDocument>
#include <QTextFrame>
#include <QTextTable>

#include <cmath>
#include <memory>

namespace cgstep {

TextPanel::TextPanel(QWidget* parent) : QTextBrowser(parent)
{
    setOpenExternalLinks(true);
    setFrameShape(QFrame::NoFrame);
    document()->setDocumentMargin(12);
}

void TextPanel::setStepText(const QString& title, const QString& markdown)
{
    markdown_ = QStringLiteral("## ") + title + QStringLiteral("\n\n") + markdown;
    setMarkdown(markdown_);
    padTables();
    fitText();
}

void TextPanel::setBaseFont(const QFont& f)
{
    base_ = f;
    hasBase_ = true;
    fitText();
}

void TextPanel::resizeEvent(QResizeEvent* e)
{
    QTextBrowser::resizeEvent(e);
    fitText();
}

void TextPanel::fitText()
{
    if (fitting_ || markdown_.isEmpty()) return;
    fitting_ = true;
    const QFont base = hasBase_ ? base_ : (window() ? window()->font() : font());
    for (double s : {1.0, 0.95, 0.9, 0.85, 0.8}) {
        scale_ = s;
        QFont f = base;
        f.setPointSizeF(base.pointSizeF() * s);
        setFont(f);
        document()->setDefaultFont(f);
        if (contentHeight(viewport()->width()) <= viewport()->height()) break;
    }
    fitting_ = false;
}

int TextPanel::contentHeight(int width) const
{
    std::unique_ptr<QTextDocument> d(document()->clone());
    d->setTextWidth(width - 4);
    return static_cast<int>(std::ceil(d->size().height())) + 4;
}

// Markdown tables come out cramped: give their cells room.
void TextPanel::padTables()
{
    for (QTextFrame* frame : document()->rootFrame()->childFrames())
        if (auto* table = qobject_cast<QTextTable*>(frame)) {
            QTextTableFormat f = table->format();
            f.setCellPadding(5);
            f.setCellSpacing(0);
            f.setBorder(0.5);
            f.setBorderBrush(QColor(0xbb, 0xbb, 0xbb));
            f.setBorderStyle(QTextFrameFormat::BorderStyle_Solid);
            table->setFormat(f);
        }
}

} // namespace cgstep
