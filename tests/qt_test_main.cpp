// The main of every Qt-side test binary: a QApplication on the offscreen platform, set here
// because gtest_discover_tests runs the binary at build time, where CTest's environment is not.
#include "session/language.hpp"
#include "session/thai_dictionary.hpp"

#include <QApplication>
#include <QFont>
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    cgstep::useLessonThaiDictionary();
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("cgstep-tests"));
    QFont f = app.font();
    f.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("Waree")});
    app.setFont(f);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
