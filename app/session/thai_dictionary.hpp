// Thai lines break at word boundaries that libthai finds with its dictionary; words it lacks
// (the lessons' loanwords: เทเลโฟโต้, วิวพอร์ต) would break in the middle. The build adds the
// words of lessons/thai-words.txt to a copy of that dictionary and compiles it in; this puts it
// where libthai reads it, before the first Thai line is laid out.
#pragma once

namespace cgstep {

// Writes the compiled-in dictionary to a folder of its own in the user's cache (once per version of it) and points
// LIBTHAI_DICTDIR there, unless the variable is set already. Call before QApplication.
void useLessonThaiDictionary();

} // namespace cgstep
