// One function per lesson program; registry.cpp lists them in lesson order.
#pragma once

#include "../program.hpp"

namespace cg {

const LessonProgram& transforms2dLesson(); // L01
const LessonProgram& clippingLesson();     // L02
const LessonProgram& screenLesson();       // L03

} // namespace cg
