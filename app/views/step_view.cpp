#include "views/step_view.hpp"

#include <QRegularExpression>

namespace cgstep {

QString fillLabelKeys(const std::string& text, const StepView::LabelFor& label)
{
    static const QRegularExpression key(QStringLiteral(R"(\{([A-Za-z0-9_.]+)\})"));
    QString s = QString::fromStdString(text);
    if (!s.contains(u'{')) return s;
    QString out;
    qsizetype last = 0;
    for (auto it = key.globalMatch(s); it.hasNext();) {
        const auto m = it.next();
        out += QStringView(s).mid(last, m.capturedStart() - last);
        out += label(m.captured(1));
        last = m.capturedEnd();
    }
    out += QStringView(s).mid(last);
    return out;
}

} // namespace cgstep
