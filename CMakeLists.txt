cmake_minimum_required(VERSION 3.20)
project(bevelrig VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "build type" FORCE)
endif()

option(BEVELRIG_WERROR "treat warnings in bevelrig's own code as errors" OFF)
option(BEVELRIG_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BEVELRIG_BUILD_TESTS "build the tests (default: when top level)" ${PROJECT_IS_TOP_LEVEL})
option(BEVELRIG_BUILD_BENCH "build the benchmarks" ${PROJECT_IS_TOP_LEVEL})

find_package(PkgConfig REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(KISSFFT REQUIRED IMPORTED_TARGET kissfft-float)
pkg_check_modules(LIBARCHIVE REQUIRED IMPORTED_TARGET libarchive)
include(cmake/CheckOdeDouble.cmake)

set(BR_WARN -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(BEVELRIG_WERROR)
  list(APPEND BR_WARN -Werror)
endif()
if(BEVELRIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the library: every .c below these folders (one concept per file) -------------------
set(BR_SRC_DIRS util scenes contact rigs)
set(BR_LIB_SRC)
foreach(d ${BR_SRC_DIRS})
  file(GLOB _s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/*.c)
  list(APPEND BR_LIB_SRC ${_s})
endforeach()
add_library(bevelrig ${BR_LIB_SRC})
add_library(bevelrig::bevelrig ALIAS bevelrig)
set_target_properties(bevelrig PROPERTIES OUTPUT_NAME bevelrig)
target_include_directories(bevelrig
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bevelrig PRIVATE ${BR_WARN})
target_compile_definitions(bevelrig PUBLIC BEVELRIG_VERSION="${PROJECT_VERSION}"
  PRIVATE BR_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
# third-party headers as SYSTEM so that -Werror applies to our code only
target_include_directories(bevelrig SYSTEM PRIVATE ${INIH_INCLUDE_DIRS} ${CJSON_INCLUDE_DIRS} ${KISSFFT_INCLUDE_DIRS}
  ${LIBARCHIVE_INCLUDE_DIRS})
target_link_libraries(bevelrig PRIVATE PkgConfig::INIH PkgConfig::KISSFFT PkgConfig::LIBARCHIVE PUBLIC PkgConfig::CJSON m)

# ---- the command-line program -------------------------------------------------------------
file(GLOB BR_APP_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.c)
add_executable(bevelrig_cli ${BR_APP_SRC})
set_target_properties(bevelrig_cli PROPERTIES OUTPUT_NAME bevelrig)
target_include_directories(bevelrig_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(bevelrig_cli SYSTEM PRIVATE ${CJSON_INCLUDE_DIRS})
target_compile_options(bevelrig_cli PRIVATE ${BR_WARN})
target_link_libraries(bevelrig_cli PRIVATE bevelrig)

if(BEVELRIG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BEVELRIG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
option(BEVELRIG_FUZZ "build the libFuzzer harnesses in tests/fuzz (clang only)" OFF)
if(BEVELRIG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

install(TARGETS bevelrig bevelrig_cli EXPORT bevelrigTargets)
install(DIRECTORY include/ DESTINATION include)
