# Shared helpers for orgsim's CMake files.

# orgsim_gtest(NAME SOURCES... LIBS ...): a GoogleTest executable registered with CTest.
function(orgsim_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
