# rl_add_module(<name> SOURCES ... HEADERS ... DEPS ...)
# Creates the library rl_<name> with the alias rl::<name>. Headers sit beside sources and are
# included as "<folder>/<file>.hpp" with the repository root on the include path; installed under
# include/rl/<folder>/.
set(RL_WARNING_FLAGS
  -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor     # a polymorphic base without a virtual destructor leaks
  -Wold-style-cast       # casts should be visible and named
  -Wcast-align
  -Wunused
  -Woverloaded-virtual   # a derived overload that hides a base virtual is a bug magnet
  -Wdouble-promotion     # float → double promotions hide precision choices
  -Wformat=2
  -Wimplicit-fallthrough)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false "may be used uninitialized" positives inside std::variant and
  # std::optional at -O2 (GCC bugs 105562, 107138); clang's -Wuninitialized still checks our code.
  list(APPEND RL_WARNING_FLAGS -Wno-maybe-uninitialized)
  # GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329).
  list(APPEND RL_WARNING_FLAGS -Wno-restrict)
endif()

function(rl_target_warnings target)
  target_compile_options(${target} PRIVATE ${RL_WARNING_FLAGS})
  if(RL_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# rl_target_test_code(<target>): the flags of test code (tests/, the workbook's checks and run
# programs), which is about half of what a build compiles. With RelWithDebInfo (the dev and asan
# presets) it carries line tables only (-g1), not full debug information: a failing test still
# gives file:line backtraces, the algorithms and lessons it tests keep -g, and the debug preset
# has everything; -g1 compiles a test file about a quarter faster. Under the sanitizers it is
# compiled at -Og, about 25 % faster to compile than -O1 (and as fast to run as -O1 on the
# network tests, where -O0 is slower), while the libraries and lessons it runs stay at -O1. Every test target gets the same flags, so one precompiled header
# still serves them all.
function(rl_target_test_code target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:RelWithDebInfo>:-g1>)
  if(RL_SANITIZE)
    target_compile_options(${target} PRIVATE -Og)
  endif()
endfunction()

set_property(GLOBAL PROPERTY RL_INSTALLED_TARGETS "")

# Precompiled headers. Most of a translation unit's compile time is spent parsing the standard
# library, Eigen and fmt (about 150,000 lines), so each module compiles them once into a PCH.
# The PCH is PRIVATE: it never reaches a project that links the installed toolkit, and every
# source still includes what it uses (the build works with RL_PCH=OFF).
# The release preset turns it off: at -O3, GCC 12 then reports false -Wstringop-overflow and
# -Warray-bounds inside std::string's inlined copies (as it does not for the same code without a
# PCH), and benchmark builds are rare enough not to need the time saved.
option(RL_PCH "Precompile the heavy standard, Eigen and fmt headers per module" ON)
set(RL_PCH_HEADERS
  <algorithm> <array> <cmath> <cstdint> <functional> <limits> <memory> <optional> <span>
  <stdexcept> <string> <string_view> <utility> <vector> <fmt/format.h>)

# rl_target_pch(<target> [HEADERS ...]): the common headers (and any extra ones) precompiled for
# <target>.
function(rl_target_pch target)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  if(RL_PCH)
    target_precompile_headers(${target} PRIVATE ${RL_PCH_HEADERS} ${ARG_HEADERS})
  endif()
endfunction()

# rl_add_module(<name> [REGISTERS] ...): REGISTERS marks a module whose sources register
# themselves at start-up (a learner, a catalogue problem: see tabular/learner_registry.hpp). A
# static library keeps only the objects that something calls, which would drop those
# registrations, so such a module is linked whole: rl::<name> is then an interface target that
# links the archive rl::<name>_archive with CMake's WHOLE_ARCHIVE feature, here and in projects
# that link the installed toolkit.
function(rl_add_module name)
  cmake_parse_arguments(ARG "REGISTERS" "FOLDER" "SOURCES;HEADERS;DEPS" ${ARGN})
  if(NOT ARG_FOLDER)
    set(ARG_FOLDER ${name})
  endif()
  set(lib rl_${name})
  if(ARG_REGISTERS)
    set(lib rl_${name}_archive)
  endif()
  if(ARG_SOURCES)
    set(scope PUBLIC)
    add_library(${lib} ${ARG_SOURCES} ${ARG_HEADERS})
    rl_target_warnings(${lib})
    # Eigen only where the module sees it (rl::text links fmt alone).
    if("Eigen3::Eigen" IN_LIST ARG_DEPS OR "rl::mdp" IN_LIST ARG_DEPS)
      rl_target_pch(${lib} HEADERS <Eigen/Core>)
    else()
      rl_target_pch(${lib})
    endif()
  else()
    # A module that has no sources yet is a header-only (INTERFACE) library.
    set(scope INTERFACE)
    add_library(${lib} INTERFACE ${ARG_HEADERS})
  endif()
  set_target_properties(${lib} PROPERTIES OUTPUT_NAME rl_${name})
  target_include_directories(${lib} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/rl>)
  target_compile_features(${lib} ${scope} cxx_std_20)
  target_link_libraries(${lib} ${scope} ${ARG_DEPS})
  if(ARG_REGISTERS)
    set_target_properties(${lib} PROPERTIES EXPORT_NAME ${name}_archive)
    add_library(rl::${name}_archive ALIAS ${lib})
    add_library(rl_${name} INTERFACE)
    # Named by its alias, which is also its name in the installed package.
    target_link_libraries(rl_${name} INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,rl::${name}_archive>")
    set_property(GLOBAL APPEND PROPERTY RL_INSTALLED_TARGETS ${lib})
  endif()
  add_library(rl::${name} ALIAS rl_${name})
  set_target_properties(rl_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY RL_INSTALLED_TARGETS rl_${name})
  install(FILES ${ARG_HEADERS} DESTINATION include/rl/${ARG_FOLDER})
endfunction()

# rl_add_module_from_folder(<name> DEPS ...): every .cpp/.hpp in the current folder (not in
# subfolders) belongs to the module. Dropping a new file pair into the folder adds it to the build.
function(rl_add_module_from_folder name)
  cmake_parse_arguments(ARG "REGISTERS" "FOLDER" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  if(NOT ARG_FOLDER)
    set(ARG_FOLDER ${name})
  endif()
  set(registers "")
  if(ARG_REGISTERS)
    set(registers REGISTERS)
  endif()
  rl_add_module(${name} ${registers} FOLDER ${ARG_FOLDER} SOURCES ${sources} HEADERS ${headers}
    DEPS ${ARG_DEPS})
endfunction()
