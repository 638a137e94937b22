// Animated export: one parameter swept while one step stays on screen (L06's θ turning the eye
// round the house), or every step of a lesson in order; written as a GIF (giflib) or, when
// the ffmpeg program is installed, an MP4.
#pragma once

#include "window/export.hpp"

#include <QString>

#include <optional>
#include <string>

namespace cg {
class LessonProgram;
}

namespace cgstep {

class MainWindow;

// NAME=FROM:TO:FRAMES: FRAMES values from FROM to TO, both ends included.
struct Sweep {
    std::string param;
    double from = 0, to = 0;
    int frames = 2;
    bool whole = false;            // an integer parameter: each value rounded
    double value(int frame) const; // frame 0 … frames − 1
};

namespace limits {
constexpr int kMinFrames = 2, kMaxFrames = 600;
}

// The sweep of `text` checked against the lesson's parameters (a number or an angle, both ends
// in its range), or nullopt with *error one line in the command line's words.
std::optional<Sweep> parseSweep(const cg::LessonProgram& program, const QString& lessonId, const QString& text,
                                QString* error);

enum class AnimationFormat { Gif, Mp4 };
// The format a file name asks for (".gif", ".mp4", any case), or nullopt.
std::optional<AnimationFormat> animationFormat(const QString& path);

struct AnimationOptions {
    QString file;
    int step = -1;                // the step a sweep stays on (0-based); −1: every step in turn
    std::optional<Sweep> sweep;
    int stepMs = 1000;            // each step's time when the steps are animated
    int frameMs = 100;            // each frame's time in a sweep: ten a second
};

// Writes the animation; the number of frames written, or −1 with *error set. The window's
// parameters, step, language, size and layout are put back afterwards.
int exportAnimation(MainWindow& window, const Lesson& lesson, const ExportOptions& look, const AnimationOptions& o,
                    QString* error);

// The ffmpeg program, or empty when it is not installed.
QString ffmpegProgram();

} // namespace cgstep
