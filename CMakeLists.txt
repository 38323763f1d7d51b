cmake_minimum_required(VERSION 3.25)
project(crossplan VERSION 0.1.0 LANGUAGES CXX)

# Layout and module rules: ../shared/DESIGN.md. Folder = namespace = CMake target.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CROSSPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CROSSPLAN_TESTS "Build the test suite" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(SUMO REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
if(CROSSPLAN_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

if(CROSSPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the read-only shared material (real-world scenarios) lives; tests skip visibly without it.
set(CROSSPLAN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The project's shared/ folder")

include(cmake/CrossplanModule.cmake)

# Modules, lowest first; dependencies point downwards only.
crossplan_module(core DEPS Eigen3::Eigen ZLIB::ZLIB)
crossplan_module(geometry DEPS crossplan::core)
crossplan_module(pomdp DEPS crossplan::core)
crossplan_module(road DEPS crossplan::geometry PkgConfig::PUGIXML)
crossplan_module(model DEPS crossplan::road crossplan::pomdp)
crossplan_module(sumo DEPS crossplan::road SUMO::libsumocpp SUMO::libtracicpp)
crossplan_module(sim DEPS crossplan::model crossplan::sumo nlohmann_json::nlohmann_json)

# The command line: every src/app/*.cpp, linked into one executable (commands self-register).
file(GLOB crossplan_app_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp)
add_executable(crossplan ${crossplan_app_sources})
target_link_libraries(crossplan PRIVATE crossplan::sim Boost::program_options
                                        nlohmann_json::nlohmann_json)
crossplan_warnings(crossplan)
if(CROSSPLAN_TESTS)
  crossplan_tests(app DEPS crossplan::sim)
endif()
# The app, sim sumo and slow tests run the crossplan binary (one SUMO per process): build it with
# them.
foreach(runner app_sumo_tests sim_sumo_tests sim_slow_tests)
  if(CROSSPLAN_TESTS AND TARGET ${runner})
    add_dependencies(${runner} crossplan)
  endif()
endforeach()
