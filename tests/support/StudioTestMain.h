#pragma once
// The main of a studio test program (tests/ui): its own settings (IsolatedSettings), the render widgets'
// surface format, the application of the organisation "HARLEY Studio Tests", then the test object's slots.
#include <QApplication>
#include <QTest>
#include <functional>
#include <type_traits>

#include "render/VtkRenderWidget.h"
#include "support/IsolatedSettings.h"

namespace harley::test {

/// Runs the slots of a `Test` in an `Application` (QApplication, or QCoreApplication for a test without
/// widgets) whose settings are the test's own; `setUp` runs once the application exists, before the test
/// object is made (an application name, attributes).
template <class Test, class Application = QApplication>
int runStudioTest(int argc, char** argv, const std::function<void()>& setUp = {}) {
  const IsolatedSettings settings;
  if constexpr (std::is_same_v<Application, QApplication>) ui::VtkRenderWidget::setDefaultSurfaceFormat();
  Application app(argc, argv);
  Application::setOrganizationName("HARLEY Studio Tests");
  if (setUp) setUp();
  Test test;
  return QTest::qExec(&test, argc, argv);
}

}  // namespace harley::test
