#include "panels/rich_label.hpp"

namespace cgstep {

RichLabel::RichLabel(QWidget* parent) : QLabel(parent)
{
    setWordWrap(true);
    setTextFormat(Qt::RichText);
}

int RichLabel::heightForWidth(int width) const
{
    if (text() != text_ || font() != font_) {
        text_ = text();
        font_ = font();
        heights_.clear();
    }
    if (const auto it = heights_.constFind(width); it != heights_.constEnd()) return *it;
    const int h = QLabel::heightForWidth(width);
    heights_.insert(width, h);
    return h;
}

} // namespace cgstep
