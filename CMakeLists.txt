cmake_minimum_required(VERSION 3.25)

project(StripPilot
    VERSION 0.1.0
    DESCRIPTION "Mission planner for a four-wheel-steered strip-farming robot"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STRIPPILOT_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(STRIPPILOT_BUILD_TESTS "Build the test suite" ON)
option(STRIPPILOT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Test SerialPort)
qt_standard_project_setup()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PROJ REQUIRED CONFIG)
find_package(GDAL REQUIRED CONFIG)
find_package(QCustomPlotQt6 REQUIRED CONFIG)  # Debian: libqcustomplot-dev
find_package(Boost 1.74 REQUIRED)  # Debian: libboost-dev; header-only Boost.Geometry

# Warning flags travel on an interface target, linked PRIVATE by every project target.
add_library(strippilot_warnings INTERFACE)
target_compile_options(strippilot_warnings INTERFACE -Wall -Wextra -Wpedantic
    $<$<BOOL:${STRIPPILOT_WERROR}>:-Werror>)
add_library(StripPilot::warnings ALIAS strippilot_warnings)

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(docs/tools)  # the programs behind docs/ figures
add_subdirectory(translations)  # after app/: links its resource into strippilot

if(STRIPPILOT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

add_subdirectory(packaging)
