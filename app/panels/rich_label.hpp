// A word-wrapped rich-text label that remembers its height for each width: QLabel lays its
// text out afresh on every heightForWidth, and a layout pass asks it many times.
#pragma once

#include <QFont>
#include <QHash>
#include <QLabel>

namespace cgstep {

class RichLabel : public QLabel {
    Q_OBJECT
public:
    explicit RichLabel(QWidget* parent = nullptr);
    int heightForWidth(int width) const override;

private:
    // The heights found for the text and font they were found with.
    mutable QString text_;
    mutable QFont font_;
    mutable QHash<int, int> heights_;
};

} // namespace cgstep
