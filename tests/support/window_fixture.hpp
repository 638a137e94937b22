// The built-in lessons and a main window of their own, shown offscreen in English, for the
// tests that drive the app as a user does.
#pragma once

#include "catalog.hpp"
#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"
#include "window/main_window.hpp"

#include <QCoreApplication>
#include <gtest/gtest.h>

#include <memory>

namespace cgstep {

struct WindowTest : ::testing::Test {
    void SetUp() override
    {
        Language::instance().set(QStringLiteral("en"));
        window = std::make_unique<MainWindow>(&builtInCatalog(), nullptr);
        window->resize(1440, 900);
        window->show();
        QCoreApplication::processEvents();
    }
    void TearDown() override
    {
        window.reset();
        Language::instance().set(QStringLiteral("en"));
    }
    // Opens `lesson` at the step with id (or kind) `step`.
    void go(const QString& lesson, const QString& step)
    {
        ASSERT_TRUE(window->openLesson(lesson));
        const int i = window->session()->indexOfStep(step);
        ASSERT_GE(i, 0) << step.toStdString();
        window->session()->setStepIndex(i);
        QCoreApplication::processEvents();
    }
    std::unique_ptr<MainWindow> window;
};

} // namespace cgstep
