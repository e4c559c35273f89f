# Shared build settings for every hnav target.
add_library(hnav_options INTERFACE)
target_compile_options(hnav_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports false -Wrestrict warnings inside libstdc++ for std::string operator+ at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(hnav_options INTERFACE -Wno-restrict)
endif()
if(HNAV_WERROR)
  target_compile_options(hnav_options INTERFACE -Werror)
endif()
# A unity build (CMAKE_UNITY_BUILD, used by CI for the Release and sanitizer suites) includes each .cpp into a batch file, so
# GCC sees classes defined in a .cpp as defined in a header and warns about their anonymous-namespace members.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hnav_options INTERFACE -Wno-subobject-linkage)
endif()
if(HNAV_SANITIZE)
  target_compile_options(hnav_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(hnav_options INTERFACE -fsanitize=address,undefined)
endif()
if(HNAV_PORTABLE)
  # Every SIMD path is compiled out; the scalar fallbacks give the same bits (tests/features).
  target_compile_definitions(hnav_options INTERFACE HNAV_PORTABLE=1)
endif()

set(HNAV_HAVE_CORE ON)

# hnav_decide(<module> [MODULES <modules...>] [PACKAGES <found-variable>:<name>...])
# Sets HNAV_HAVE_<MODULE>: ON when HNAV_WITH_<MODULE> is ON, every module it builds on is built and every package
# was found (its variable is true). Otherwise the module is skipped with one configure message naming why.
function(hnav_decide module)
  cmake_parse_arguments(ARG "" "" "MODULES;PACKAGES" ${ARGN})
  string(TOUPPER ${module} upper)
  set(missing "")
  if(NOT HNAV_WITH_${upper})
    set(missing "HNAV_WITH_${upper}=OFF")
  else()
    foreach(dep IN LISTS ARG_MODULES)
      string(TOUPPER ${dep} dep_upper)
      if(NOT HNAV_HAVE_${dep_upper})
        list(APPEND missing "module ${dep}")
      endif()
    endforeach()
    foreach(entry IN LISTS ARG_PACKAGES)
      string(REPLACE ":" ";" parts "${entry}")
      list(GET parts 0 variable)
      list(GET parts 1 name)
      if(NOT ${variable})
        list(APPEND missing "${name}")
      endif()
    endforeach()
    if(missing)
      list(JOIN missing ", " text)
      set(missing "missing ${text}")
    endif()
  endif()
  if(missing)
    message(STATUS "hnav: skipping module ${module} (${missing})")
    set(HNAV_HAVE_${upper} OFF PARENT_SCOPE)
  else()
    set(HNAV_HAVE_${upper} ON PARENT_SCOPE)
  endif()
endfunction()

# hnav_have_definitions(<target> <PRIVATE|PUBLIC>)
# Adds HNAV_HAVE_<MODULE>=1 for every module that is built, so a program compiles only the parts it has.
function(hnav_have_definitions target scope)
  foreach(module core ${HNAV_OPTIONAL_MODULES})
    string(TOUPPER ${module} upper)
    if(HNAV_HAVE_${upper})
      target_compile_definitions(${target} ${scope} HNAV_HAVE_${upper}=1)
    endif()
  endforeach()
endfunction()

# hnav_module(NAME <module> DEPS <targets...> PRIVATE_DEPS <targets...> [DRAWING <stems...>] [EXCLUDE <files...>])
# Builds library hnav_<module> (exported as hnav::<module>) from src/<module>/*.cpp with public headers in
# include/hnav/<module>/. DRAWING: stems of a source and header pair that draw pictures, built (and installed) only
# with hnav::viz, which then becomes a private dependency. EXCLUDE: source files of src/<module>/ left out.
function(hnav_module)
  cmake_parse_arguments(ARG "" "NAME" "DEPS;PRIVATE_DEPS;DRAWING;EXCLUDE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${ARG_NAME}/*.cpp)
  set(excluded_headers "")
  if(ARG_DRAWING AND HNAV_HAVE_VIZ)
    list(APPEND ARG_PRIVATE_DEPS hnav::viz)
  elseif(ARG_DRAWING)
    foreach(stem IN LISTS ARG_DRAWING)
      list(APPEND ARG_EXCLUDE ${stem}.cpp)
      list(APPEND excluded_headers ${stem}.hpp)
    endforeach()
  endif()
  foreach(file IN LISTS ARG_EXCLUDE)
    list(REMOVE_ITEM sources ${PROJECT_SOURCE_DIR}/src/${ARG_NAME}/${file})
  endforeach()
  add_library(hnav_${ARG_NAME} STATIC ${sources})
  add_library(hnav::${ARG_NAME} ALIAS hnav_${ARG_NAME})
  set_target_properties(hnav_${ARG_NAME} PROPERTIES EXPORT_NAME ${ARG_NAME})
  target_include_directories(hnav_${ARG_NAME} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                              PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(hnav_${ARG_NAME} PUBLIC ${ARG_DEPS}
                                         PRIVATE $<BUILD_INTERFACE:hnav_options> ${ARG_PRIVATE_DEPS})
  # What cmake/HnavInstall.cmake needs: the modules built, the hnav modules each links, headers not built.
  set(module_deps "")
  foreach(dep IN LISTS ARG_DEPS ARG_PRIVATE_DEPS)
    if(dep MATCHES "^hnav::(.+)$")
      list(APPEND module_deps ${CMAKE_MATCH_1})
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY HNAV_MODULES ${ARG_NAME})
  set_property(GLOBAL PROPERTY HNAV_MODULE_DEPS_${ARG_NAME} "${module_deps}")
  set_property(GLOBAL PROPERTY HNAV_EXCLUDED_HEADERS_${ARG_NAME} "${excluded_headers}")
endfunction()

# hnav_test_suite(NAME <module> DEPS <targets...> [EXCLUDE <files...>])
# One GoogleTest executable per module from tests/<module>/*.cpp (less the EXCLUDE files). Tests that need $HNAV_DATA_DIR call
# GTEST_SKIP() << "skipped: <file> not found", which ctest reports as "Skipped".
# NO_LEAK_CHECK: under the sanitizers, LeakSanitizer is switched off for this suite (ASan and UBSan stay on) —
# for suites that load Mesa's GL driver, whose threads leave runtime allocations without a frame of ours.
function(hnav_test_suite)
  cmake_parse_arguments(ARG "NO_LEAK_CHECK" "NAME" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${ARG_NAME}/*.cpp)
  foreach(file IN LISTS ARG_EXCLUDE)
    list(REMOVE_ITEM sources ${PROJECT_SOURCE_DIR}/tests/${ARG_NAME}/${file})
  endforeach()
  if(NOT sources)
    message(WARNING "tests/${ARG_NAME}/ has no test sources yet")
    return()
  endif()
  add_executable(test_${ARG_NAME} ${sources})
  target_link_libraries(test_${ARG_NAME} PRIVATE ${ARG_DEPS} hnav_test_support GTest::gtest GTest::gtest_main
                                                 hnav_options)
  set(leak_option "")
  if(ARG_NO_LEAK_CHECK AND HNAV_SANITIZE)
    set(leak_option ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
  gtest_discover_tests(test_${ARG_NAME}
    DISCOVERY_TIMEOUT 60
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
               ENVIRONMENT "HNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp"
               ${leak_option})
endfunction()
