#pragma once
// main() for GUI tests: the editor's OpenGL format must be set before the application exists.

#include <QApplication>
#include <QTest>

#include "ui/app/software_rendering.h"
#include "ui/app/surface_format.h"

#define CHAOREO_GUI_TEST_MAIN(TestClass)         \
  int main(int argc, char* argv[]) {             \
    chaoreo::keepFreedMemoryForRendering();      \
    chaoreo::useEditorSurfaceFormat();           \
    QApplication application(argc, argv);        \
    TestClass test;                              \
    return QTest::qExec(&test, argc, argv);      \
  }
