cmake_minimum_required(VERSION 3.22)
project(passgrad VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "RoboCup 2D team whose midfielders learn pass selection by policy gradient, with an rcssserver-compatible simulator")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin, so scripts need to know one folder only.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(PASSGRAD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PASSGRAD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(PASSGRAD_SANITIZE "Build with ASan and UBSan" OFF)
option(PASSGRAD_LTO "Link player and soccer_server with link-time optimisation (GCC, Release)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
# zlib (Debian's zlib1g-dev): the server writes the game log gzipped as it goes
# (server::game_log_compression), so a series needs no gzip pass over 20 MB after every game.
find_package(ZLIB REQUIRED)
# ISA-L's igzip (Debian's libisal-dev) writes the level-1 game logs of a series: a fifth of zlib's
# CPU for a smaller file, about 2 % of a series game's CPU time (see src/server/log/igzip_writer.h).
find_path(ISAL_INCLUDE_DIR isa-l/igzip_lib.h)
find_library(ISAL_LIBRARY isal)
if(NOT ISAL_INCLUDE_DIR OR NOT ISAL_LIBRARY)
  message(FATAL_ERROR "ISA-L not found: install Debian's libisal-dev (scripts/setup.sh does)")
endif()
add_library(ISAL::isal UNKNOWN IMPORTED)
set_target_properties(ISAL::isal PROPERTIES IMPORTED_LOCATION "${ISAL_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${ISAL_INCLUDE_DIR}")

# Warnings for our own targets only; third-party headers come in as SYSTEM.
add_library(passgrad_warnings INTERFACE)
target_compile_options(passgrad_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wformat=2
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# A series runs 22 players and a server per game: link-time optimisation of those two programs
# cut a series game's CPU time by about 3 % (six games with --jobs 2, four rounds, the same games).
# Objects are fat (IR and machine code), so every other program and test links their machine code
# (-fno-lto: GCC's linker plugin would otherwise optimise every link, minutes more per build).
if(PASSGRAD_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND NOT PASSGRAD_FUZZ AND NOT PASSGRAD_SANITIZE)
  add_compile_options(-flto=auto -ffat-lto-objects)
  add_link_options("$<IF:$<BOOL:$<TARGET_PROPERTY:PASSGRAD_LTO_PROGRAM>>,-flto=auto,-fno-lto>")
endif()

if(PASSGRAD_FUZZ)
  # Instrument every library for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PASSGRAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Modules, in dependency order (common <- worldmodel <- skills <- agent; server uses common only).
set(PASSGRAD_MODULES common worldmodel skills learning formations agent server experiment)
foreach(module IN LISTS PASSGRAD_MODULES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

if(PASSGRAD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(PASSGRAD_FUZZ)
  add_subdirectory(fuzz)
endif()
