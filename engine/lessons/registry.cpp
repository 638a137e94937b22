#include "lessons/lessons.hpp"

namespace cg {

const std::vector<const LessonProgram*>& lessonPrograms()
{
    static const std::vector<const LessonProgram*> all = {
        &transforms2dLesson(), &clippingLesson(), &screenLesson(), &transforms3dLesson(),
        &axesLesson(),         &viewingLesson(),  &depthLesson(),  &backfaceLesson(), &hiddenLinesLesson(),
        &imageSpaceLesson(),   &lightLesson(), &sphereLesson(),
    };
    return all;
}

const LessonProgram* findLessonProgram(std::string_view id)
{
    for (const LessonProgram* p : lessonPrograms())
        if (p->id() == id) return p;
    return nullptr;
}

} // namespace cg
