// One function per lesson program; registry.cpp lists them in lesson order.
#pragma once

#include "core/program.hpp"

namespace cg {

const LessonProgram& transforms2dLesson(); // L01
const LessonProgram& clippingLesson();     // L02
const LessonProgram& screenLesson();       // L03
const LessonProgram& transforms3dLesson(); // L04
const LessonProgram& axesLesson();         // L05
const LessonProgram& viewingLesson();      // L06
const LessonProgram& depthLesson();        // L07
const LessonProgram& backfaceLesson();     // L08
const LessonProgram& hiddenLinesLesson();  // L09
const LessonProgram& imageSpaceLesson();   // L10
const LessonProgram& lightLesson();        // L11
const LessonProgram& sphereLesson();       // L12

} // namespace cg
