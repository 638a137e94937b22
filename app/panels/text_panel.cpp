#include "panels/text_panel.hpp"

#include "panels/typeset.hpp"

#include <QScrollBar>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextTable>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <memory>

namespace cgstep {

namespace {
constexpr double kPictureRatio = 2; // formula pictures at twice the pixels: sharp on exports at 2×
}

TextPanel::TextPanel(QWidget* parent) : QTextBrowser(parent)
{
    setOpenExternalLinks(true);
    setFrameShape(QFrame::NoFrame);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // the text wraps; a formula is drawn to fit
    document()->setDocumentMargin(12);
}

void TextPanel::setStepText(const QString& title, const QString& markdown)
{
    markdown_ = QStringLiteral("## ") + title + QStringLiteral("\n\n") + markdown;
    renderedSize_ = {};
    fitText();
}

void TextPanel::render(const QFont& f)
{
    setFont(f);
    const double margin = document()->documentMargin();
    const double width = viewport()->width() - 2 * margin;
    const Typeset t = typesetMarkdown(markdown_, f, width, kPictureRatio);
    images_ = t.images;
    formulas_ = static_cast<int>(t.images.size());
    // Built apart from the panel and then shown: the panel's own document is laid out again after
    // each block, picture and table put in, a new one once (its pictures still come from
    // loadResource: the panel is its parent).
    auto* doc = new QTextDocument(this);
    doc->setDocumentMargin(margin);
    doc->setDefaultFont(f);
    doc->setMarkdown(t.markdown);
    alignImages(doc);
    padTables(doc);
    // The first document is the text control's, which deletes it in setDocument; later ones are ours.
    QTextDocument* old = document();
    const bool ours = old->parent() == this;
    setDocument(doc);
    if (ours) old->deleteLater();
}

QVariant TextPanel::loadResource(int type, const QUrl& name)
{
    // The formulas' pictures of the text on screen, by number.
    if (type == QTextDocument::ImageResource && name.scheme() == QLatin1String("formula")) {
        bool ok = false;
        const int i = name.path().toInt(&ok);
        if (ok && i >= 0 && i < static_cast<int>(images_.size())) return images_[static_cast<std::size_t>(i)];
    }
    return QTextBrowser::loadResource(type, name);
}

bool TextPanel::formulasFit() const
{
    const double room = viewport()->width() - 2 * document()->documentMargin() + 1;
    return std::all_of(images_.begin(), images_.end(),
                       [&](const QImage& i) { return i.width() / i.devicePixelRatio() <= room; });
}

int TextPanel::contentHeight(int width) const
{
    // The document is laid out at its page's width, the viewport's once the panel has been laid
    // out: then its own height serves, with no second layout.
    if (width == viewport()->width() && document()->pageSize().width() == width)
        return static_cast<int>(std::ceil(document()->size().height())) + 2;
    // Another width: a copy laid out there, with the formulas' pictures (the copy cannot ask this panel).
    std::unique_ptr<QTextDocument> d(document()->clone());
    for (std::size_t i = 0; i < images_.size(); ++i)
        d->addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("formula:%1").arg(i)), images_[i]);
    d->setTextWidth(width);
    return static_cast<int>(std::ceil(d->size().height())) + 2;
}

void TextPanel::setBaseFont(const QFont& f)
{
    base_ = f;
    hasBase_ = true;
    renderedSize_ = {};
    fitText();
}

void TextPanel::resizeEvent(QResizeEvent* e)
{
    QTextBrowser::resizeEvent(e);
    if (viewport()->size() != renderedSize_) fitText();
}

void TextPanel::fitText()
{
    if (fitting_ || markdown_.isEmpty()) return;
    fitting_ = true;
    const QFont base = hasBase_ ? base_ : (window() ? window()->font() : font());
    // Never below 85 %: smaller than that a projector loses it, and the lesson's text is too long.
    for (double s : {1.0, 0.95, 0.9, 0.85}) {
        scale_ = s;
        QFont f = base;
        f.setPointSizeF(base.pointSizeF() * s);
        render(f);
        if (contentHeight(viewport()->width()) <= viewport()->height()) break;
    }
    renderedSize_ = viewport()->size();
    fitting_ = false;
}

// A formula's picture sits on the line's middle, as a formula does among words.
void TextPanel::alignImages(QTextDocument* doc)
{
    QTextCursor c(doc);
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextFragment frag = it.fragment();
            QTextCharFormat f = frag.charFormat();
            if (!f.isImageFormat()) continue;
            f.setVerticalAlignment(QTextCharFormat::AlignMiddle);
            c.setPosition(frag.position());
            c.setPosition(frag.position() + frag.length(), QTextCursor::KeepAnchor);
            c.setCharFormat(f);
        }
}

// Markdown tables come out cramped: give their cells room.
void TextPanel::padTables(QTextDocument* doc)
{
    for (QTextFrame* frame : doc->rootFrame()->childFrames())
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
