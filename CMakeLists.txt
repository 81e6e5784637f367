cmake_minimum_required(VERSION 3.22)
project(stemsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STEMSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STEMSIM_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
# GCC 12 reports -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2/-O3, a known
# false positive (GCC bug 105651, fixed in GCC 13); every other warning stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(STEMSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(STEMSIM_SANITIZE)
  # -O1 as the AddressSanitizer documentation advises: unoptimised Eigen code ran the sanitized
  # suite ~130x slower than Release (one CLI test: 144 s against 1.1 s); asserts stay on.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
# Debian ships float and double Bullet builds; only the double one is right at stem scale.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)

# Where shipped machines and meshes live (used by tests and the default run).
set(STEMSIM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
