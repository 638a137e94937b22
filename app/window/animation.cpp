#include "window/animation.hpp"

#include "session/lesson_session.hpp"
#include "session/number_format.hpp"
#include "views/step_view.hpp"
#include "window/gif_writer.hpp"
#include "window/main_window.hpp"

#include "core/program.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>

#include <cmath>
#include <memory>

namespace cgstep {

double Sweep::value(int frame) const
{
    const double v = frames <= 1 ? from : from + (to - from) * frame / (frames - 1);
    return whole ? std::round(v) : v;
}

namespace {

QString rangeText(const cg::ParamSpec& p)
{
    return QStringLiteral("%1 to %2").arg(formatNumber(p.min), formatNumber(p.max));
}

// Where the frames go: a GIF through giflib, or an MP4 through ffmpeg reading raw frames.
class FrameSink {
public:
    virtual ~FrameSink() = default;
    virtual bool add(const QImage& frame, int ms) = 0;
    virtual bool finish() = 0;
    QString error;
};

class GifSink : public FrameSink {
public:
    GifSink(const QString& path, QSize size) { opened_ = gif_.open(path, size) || (error = gif_.error(), false); }
    bool opened() const { return opened_; }
    bool add(const QImage& frame, int ms) override { return gif_.addFrame(frame, ms) || (error = gif_.error(), false); }
    bool finish() override { return gif_.close() || (error = gif_.error(), false); }

private:
    GifWriter gif_;
    bool opened_ = false;
};

// ffmpeg reads the frames on its standard input at a steady rate of one frame per `ms`.
class Mp4Sink : public FrameSink {
public:
    Mp4Sink(const QString& program, const QString& path, QSize size, int ms) : size_(size)
    {
        const QString rate = QStringLiteral("%1/%2").arg(1000).arg(ms);
        ffmpeg_.setProgram(program);
        ffmpeg_.setArguments({QStringLiteral("-y"), QStringLiteral("-loglevel"), QStringLiteral("error"),
                              QStringLiteral("-f"), QStringLiteral("rawvideo"), QStringLiteral("-pix_fmt"),
                              QStringLiteral("rgb24"), QStringLiteral("-s"),
                              QStringLiteral("%1x%2").arg(size.width()).arg(size.height()), QStringLiteral("-framerate"),
                              rate, QStringLiteral("-i"), QStringLiteral("-"), QStringLiteral("-vf"),
                              QStringLiteral("pad=ceil(iw/2)*2:ceil(ih/2)*2"), QStringLiteral("-pix_fmt"),
                              QStringLiteral("yuv420p"), QStringLiteral("-r"), QStringLiteral("25"), path});
        ffmpeg_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        ffmpeg_.start();
        if (!ffmpeg_.waitForStarted()) error = QStringLiteral("cannot start %1").arg(program);
    }
    bool started() const { return error.isEmpty(); }
    bool add(const QImage& frame, int) override
    {
        QImage rgb = frame.convertToFormat(QImage::Format_RGB888);
        if (rgb.size() != size_) rgb = rgb.scaled(size_, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
        for (int y = 0; y < rgb.height(); ++y) {
            const char* line = reinterpret_cast<const char*>(rgb.constScanLine(y));
            if (ffmpeg_.write(line, rgb.width() * 3) < 0) return (error = QStringLiteral("ffmpeg stopped reading"), false);
        }
        return ffmpeg_.waitForBytesWritten(-1) || ffmpeg_.bytesToWrite() == 0;
    }
    bool finish() override
    {
        ffmpeg_.closeWriteChannel();
        if (!ffmpeg_.waitForFinished(-1) || ffmpeg_.exitStatus() != QProcess::NormalExit || ffmpeg_.exitCode() != 0) {
            error = QStringLiteral("ffmpeg failed (exit code %1)").arg(ffmpeg_.exitCode());
            return false;
        }
        return true;
    }

private:
    QProcess ffmpeg_;
    QSize size_;
};

std::unique_ptr<FrameSink> openSink(const QString& path, QSize size, int ms, QString* error)
{
    if (const QString dir = QFileInfo(path).absolutePath(); !QDir().mkpath(dir)) {
        *error = QCoreApplication::translate("Export", "cannot create the folder %1").arg(dir);
        return nullptr;
    }
    if (animationFormat(path) == AnimationFormat::Mp4) {
        const QString program = ffmpegProgram();
        if (program.isEmpty()) {
            *error = QStringLiteral("an MP4 is written by the ffmpeg program, which is not installed "
                                    "(apt install ffmpeg); a .gif needs nothing more");
            return nullptr;
        }
        auto sink = std::make_unique<Mp4Sink>(program, path, size, ms);
        if (!sink->started()) return (*error = sink->error, nullptr);
        return sink;
    }
    auto sink = std::make_unique<GifSink>(path, size);
    if (!sink->opened()) return (*error = sink->error, nullptr);
    return sink;
}

} // namespace

std::optional<AnimationFormat> animationFormat(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("gif")) return AnimationFormat::Gif;
    if (suffix == QLatin1String("mp4")) return AnimationFormat::Mp4;
    return std::nullopt;
}

QString ffmpegProgram()
{
    return QStandardPaths::findExecutable(QStringLiteral("ffmpeg"));
}

std::optional<Sweep> parseSweep(const cg::LessonProgram& program, const QString& lessonId, const QString& text,
                                QString* error)
{
    static const QRegularExpression re(QStringLiteral("^([A-Za-z_][A-Za-z0-9_]*)=([^:]+):([^:]+):(\\d+)$"));
    const auto m = re.match(text.trimmed());
    const QString accepted = QStringLiteral("NAME=FROM:TO:FRAMES, as theta=0:360:73");
    if (!m.hasMatch())
        return (*error = QStringLiteral("--animate '%1' is not NAME=FROM:TO:FRAMES (accepted: %2)").arg(text, accepted),
                std::nullopt);
    Sweep s;
    s.param = m.captured(1).toStdString();
    const cg::ParamSpec* spec = program.param(s.param);
    if (!spec) {
        QStringList names;
        for (const auto& p : program.params())
            if (p.kind != cg::ParamKind::Choice) names << QString::fromStdString(p.name);
        return (*error = QStringLiteral("%1 has no parameter '%2' to animate (parameters: %3)")
                             .arg(lessonId, m.captured(1), names.join(QStringLiteral(", "))),
                std::nullopt);
    }
    if (spec->kind == cg::ParamKind::Choice)
        return (*error = QStringLiteral("--animate: %1's %2 is a choice, not a number to sweep").arg(lessonId, m.captured(1)),
                std::nullopt);
    bool okFrom = false, okTo = false;
    s.from = m.captured(2).trimmed().toDouble(&okFrom);
    s.to = m.captured(3).trimmed().toDouble(&okTo);
    s.frames = m.captured(4).toInt();
    s.whole = spec->kind == cg::ParamKind::Integer;
    if (!okFrom || !okTo || !std::isfinite(s.from) || !std::isfinite(s.to))
        return (*error = QStringLiteral("--animate '%1': FROM and TO must be numbers (accepted: %2)").arg(text, accepted),
                std::nullopt);
    for (double v : {s.from, s.to})
        if (program.check(s.param, v) != cg::ParamProblem::None)
            return (*error = QStringLiteral("--animate '%1': %2 is out of %3's range (accepted: %4)")
                                 .arg(text, formatNumber(v), m.captured(1), rangeText(*spec)),
                    std::nullopt);
    if (s.frames < limits::kMinFrames || s.frames > limits::kMaxFrames)
        return (*error = QStringLiteral("--animate '%1': %2 frames is out of range (accepted: %3 to %4)")
                             .arg(text)
                             .arg(m.captured(4))
                             .arg(limits::kMinFrames)
                             .arg(limits::kMaxFrames),
                std::nullopt);
    return s;
}

int exportAnimation(MainWindow& window, const Lesson& lesson, const ExportOptions& look, const AnimationOptions& o,
                    QString* error)
{
    LessonSession* s = window.session();
    const cg::Params paramsBefore = s->params();
    int written = -1;
    {
        WindowForExport dressed(window, lesson, look);
        const QImage first = o.sweep ? QImage() : dressed.grabStep(0);
        const QSize size = (o.sweep ? dressed.grabStep(std::max(0, o.step)) : first).size();
        const int ms = o.sweep ? o.frameMs : o.stepMs;
        std::unique_ptr<FrameSink> sink = openSink(o.file, size, ms, error);
        if (!sink) return -1;
        written = 0;
        const int count = o.sweep ? o.sweep->frames : s->stepCount();
        // A sweep's views are fitted once over all its values, so that the frames hold still.
        if (o.sweep) {
            for (StepView* v : window.stepViews()) v->holdFit(true);
            for (int k = 0; k < count; ++k) s->setParam(QString::fromStdString(o.sweep->param), o.sweep->value(k));
        }
        for (int k = 0; k < count; ++k) {
            QImage frame;
            if (o.sweep) {
                const QString name = QString::fromStdString(o.sweep->param);
                s->setParam(name, o.sweep->value(k)); // the run keeps the same step
                frame = dressed.grabCurrent();
            } else {
                frame = k == 0 ? first : dressed.grabStep(k);
            }
            if (!sink->add(frame, ms)) {
                *error = sink->error;
                written = -1;
                break;
            }
            ++written;
        }
        if (written >= 0 && !sink->finish()) {
            *error = sink->error;
            written = -1;
        }
    }
    for (StepView* v : window.stepViews()) v->holdFit(false);
    s->setParams(paramsBefore);
    return written;
}

} // namespace cgstep
