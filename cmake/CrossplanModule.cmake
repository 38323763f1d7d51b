# crossplan_warnings(target): our code builds warning-free, and warnings are errors.
function(crossplan_warnings target)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
    if(CROSSPLAN_SANITIZE)
      # GCC 12 reports false "may be used uninitialized" inside libstdc++ (<regex>,
      # std::function) once ASan instruments it; the release build keeps it as an error.
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
endfunction()

# crossplan_tests(module DEPS ...): one GoogleTest executable per label from tests/<module>/.
#   *_test.cpp        -> <module>_tests        label unit
#   *_sumo_test.cpp   -> <module>_sumo_tests   label sumo (runs SUMO or its tools)
#   *_slow_test.cpp   -> <module>_slow_tests   labels slow and sumo
# Test helpers shared by a module's tests: tests/<module>/support/*.cpp (linked into each).
function(crossplan_tests module)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  set(dir ${PROJECT_SOURCE_DIR}/tests/${module})
  file(GLOB all CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  file(GLOB sumo CONFIGURE_DEPENDS ${dir}/*_sumo_test.cpp)
  file(GLOB slow CONFIGURE_DEPENDS ${dir}/*_slow_test.cpp)
  file(GLOB support CONFIGURE_DEPENDS ${dir}/support/*.cpp)
  set(unit ${all})
  if(sumo OR slow)
    list(REMOVE_ITEM unit ${sumo} ${slow})
  endif()
  foreach(kind unit sumo slow)
    if(NOT ${kind})
      continue()
    endif()
    if(kind STREQUAL "unit")
      set(exe ${module}_tests)
    else()
      set(exe ${module}_${kind}_tests)
    endif()
    add_executable(${exe} ${${kind}} ${support})
    target_link_libraries(${exe} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${exe} PRIVATE
      CROSSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      CROSSPLAN_SHARED_DIR="${CROSSPLAN_SHARED_DIR}"
      CROSSPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
    crossplan_warnings(${exe})
    # Slow tests are closed-loop runs: they run SUMO too (ctest -L sumo selects them).
    set(labels ${kind})
    if(kind STREQUAL "slow")
      set(labels "slow\\;sumo")
    endif()
    gtest_discover_tests(${exe} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${labels} ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
  endforeach()
endfunction()

# crossplan_module(name DEPS ...): library crossplan_<name> (alias crossplan::<name>) from
# src/<name>/*.cpp with headers in include/crossplan/<name>/; header-only when src/<name> is empty.
function(crossplan_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  set(target crossplan_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(${target} PUBLIC ${M_DEPS})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${M_DEPS})
  endif()
  crossplan_warnings(${target})
  add_library(crossplan::${name} ALIAS ${target})
  if(CROSSPLAN_TESTS)
    crossplan_tests(${name} DEPS ${target})
  endif()
endfunction()
