#include "panels/text_panel.hpp"

#include <QTextDocument>
#include <QTextFrame>
#include <QTextTable>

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
