#include "session/json_locate.hpp"

#include <algorithm>

namespace cgstep {

namespace {

// A scanner of well-formed JSON (the text has already parsed) that skips or enters values.
class Scanner {
public:
    explicit Scanner(const QByteArray& t) : t_(t) {}

    qsizetype find(const JsonPath& path)
    {
        i_ = 0;
        space();
        return find(path, 0);
    }

private:
    qsizetype find(const JsonPath& path, qsizetype depth)
    {
        if (depth == path.size()) return i_;
        const auto& part = path[depth];
        if (peek() == '{' && std::holds_alternative<QString>(part)) {
            ++i_;
            space();
            while (peek() == '"') {
                const qsizetype keyAt = i_;
                const QString key = string();
                space();
                ++i_; // ':'
                space();
                if (key == std::get<QString>(part)) return depth + 1 == path.size() ? keyAt : find(path, depth + 1);
                skip();
                separator();
            }
            return -1;
        }
        if (peek() == '[' && std::holds_alternative<int>(part)) {
            ++i_;
            space();
            for (int index = 0; peek() != ']' && i_ < t_.size(); ++index) {
                if (index == std::get<int>(part)) return find(path, depth + 1);
                skip();
                separator();
            }
        }
        return -1;
    }

    char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
    // Past a value's end: spaces, a comma if there is one, and the spaces after it.
    void separator()
    {
        space();
        if (peek() == ',') {
            ++i_;
            space();
        }
    }
    void space()
    {
        while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '\t')) ++i_;
    }
    QString string()
    {
        const qsizetype start = ++i_;
        while (i_ < t_.size() && t_[i_] != '"') i_ += t_[i_] == '\\' ? 2 : 1;
        return QString::fromUtf8(t_.mid(start, (i_++) - start));
    }
    void skip()
    {
        const char c = peek();
        if (c == '"') {
            string();
            return;
        }
        if (c == '{' || c == '[') {
            int depth = 0;
            do {
                const char d = peek();
                if (d == '"') {
                    string();
                    continue;
                }
                if (d == '{' || d == '[') ++depth;
                if (d == '}' || d == ']') --depth;
                ++i_;
            } while (depth > 0 && i_ < t_.size());
            return;
        }
        while (i_ < t_.size() && !QByteArray(",]} \n\r\t").contains(t_[i_])) ++i_;
    }

    const QByteArray& t_;
    qsizetype i_ = 0;
};

} // namespace

qsizetype jsonOffset(const QByteArray& text, const JsonPath& path) { return Scanner(text).find(path); }

int lineAtOffset(const QByteArray& text, qsizetype offset)
{
    offset = std::clamp<qsizetype>(offset, 0, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

int jsonLine(const QByteArray& text, const JsonPath& path)
{
    for (qsizetype n = path.size(); n >= 0; --n)
        if (const qsizetype at = jsonOffset(text, path.first(n)); at >= 0) return lineAtOffset(text, at);
    return 1;
}

QString jsonPathText(const JsonPath& path)
{
    QString out;
    for (const auto& part : path) {
        if (const auto* key = std::get_if<QString>(&part))
            out += (out.isEmpty() ? QString() : QStringLiteral(".")) + *key;
        else
            out += QStringLiteral("[%1]").arg(std::get<int>(part));
    }
    return out;
}

} // namespace cgstep
