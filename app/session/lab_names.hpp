// The words of the Lab: a stage's, a method's, an error unit's and a parameter's id as the reader
// sees it, translated (context "Lab"); an id without words is shown as it is.
#pragma once

#include <QString>

#include <string>

namespace cgstep {

QString stageName(const std::string& id);
QString methodName(const std::string& id);
QString unitName(const std::string& id);
QString paramName(const std::string& id);

} // namespace cgstep
