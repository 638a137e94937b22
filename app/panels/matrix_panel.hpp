// Every matrix of the step, painted as a matrix: its caption, its name, its symbolic form and
// its numbers for the current parameters (a product names its factors); then the step's
// scalars and decisions in words. The panel fits its room: each matrix on one row or stacked,
// and when even that is too tall, everything a little smaller, so that no result of the step
// is ever scrolled out of sight at the window's usual sizes.
#pragma once

#include "core/record.hpp"
#include "panels/matrix_grid.hpp"

#include <QWidget>

#include <functional>
#include <optional>

class QLabel;
class QVBoxLayout;

namespace cgstep {

// One matrix: "T1 = [symbols] = [numbers]", or stacked when the panel is narrow.
class MatrixView : public QWidget {
    Q_OBJECT
public:
    MatrixView(const cg::MatrixRecord& m, const QString& caption, const QString& symbol = {}, QWidget* parent = nullptr);

    const cg::MatrixRecord& matrix() const { return m_; }
    // The numbers as shown on screen, row by row (what a test compares with the engine's).
    QStringList shownNumbers() const;
    // Every word it shows: the caption, the name and the symbols.
    QString shownText() const;

    // Lays the matrix out for a panel `w` pixels wide: one row when it fits, else stacked.
    void setAvailableWidth(int w);
    QSize sizeHint() const override { return size_; }
    QSize minimumSizeHint() const override { return size_; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    // The numbers' and the symbols' grids, measured once for each text size the panel tries.
    struct Grids {
        MatrixGrid numbers, symbols;
    };
    const Grids& grids() const;
    const MatrixGrid& numberGrid() const { return grids().numbers; }
    const MatrixGrid& symbolGrid() const { return grids().symbols; }
    double leftWidth() const;   // "T = T1 · T2 · T3 = " before the matrices, side by side
    enum class Layout { Wide, Half, Stacked };
    double wideWidth() const;   // all on one row
    double halfWidth() const;   // "T1 = symbols" on one row, "= numbers" below them
    double narrowWidth() const; // name above, "= symbols" and "= numbers" below
    int heightFor(Layout layout) const;
    QFont headFont() const;
    QFont numberFont() const;
    QFont symbolFont() const;
    double captionHeight() const;
    QFont captionFont() const;

    cg::MatrixRecord m_;
    QString caption_, symbol_;
    QStringList numbers_, symbols_;
    Layout layout_ = Layout::Wide;
    int captionWidth_ = 100000;
    QSize size_;
    mutable std::optional<Grids> grids_;
    mutable QFont gridsFont_;
};

class MatrixPanel : public QWidget {
    Q_OBJECT
public:
    using LabelFor = std::function<QString(const QString& key)>;
    explicit MatrixPanel(QWidget* parent = nullptr);

    void setStep(const cg::Step* step, const LabelFor& label);
    QList<MatrixView*> matrixViews() const;
    QString valuesText() const; // the scalars and decisions as shown
    // The text size the panel settled on to fit its room, as a fraction of the window's.
    double fitScale() const { return scale_; }
    // Lays the content out again for the room the scroll area gives (after a text size change).
    void refit();
    // About the height the content needs at `width` at the window's own text size (the panel may
    // be showing it smaller: heights go with the text size).
    int naturalHeight(int width) const { return static_cast<int>(contentHeight(width) / scale_); }
    // Whether everything shows in the room the scroll area gives, with no scroll.
    bool fitsRoom() const;
    // Every word the panel shows, for the language tests.
    QStringList shownTexts() const;

signals:
    // A row of a decision table was clicked: the id of the step it was decided on.
    void stepLinkActivated(const QString& stepId);

protected:
    void changeEvent(QEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    bool eventFilter(QObject* o, QEvent* e) override;

private:
    void retranslate();
    void layOutMatrices();
    int contentHeight(int width) const;
    QVBoxLayout* matrices_;
    QLabel* scalars_;
    QLabel* values_; // decisions
    QLabel* empty_;
    bool hasContent_ = false;
    bool fitting_ = false;
    double scale_ = 1;
};

} // namespace cgstep
