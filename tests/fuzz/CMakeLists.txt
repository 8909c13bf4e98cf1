# libFuzzer harnesses (BEVELRIG_FUZZ=ON; clang only). tools/run-fuzz.sh configures, builds and
# runs them on their seed corpora in tests/fuzz/corpus/<harness>/.
#
# Why a second library: libFuzzer wants the code under test built with coverage instrumentation
# (-fsanitize=fuzzer-no-link) and the sanitizers, and only the harness itself linked with
# -fsanitize=fuzzer (which brings libFuzzer's main). So the library's sources are compiled once
# more, here only, into bevelrig_fuzzlib; the normal targets stay as they are.
if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BEVELRIG_FUZZ=ON needs clang with libFuzzer (Debian: clang "
                      "libclang-rt-14-dev); the C compiler is ${CMAKE_C_COMPILER_ID} "
                      "(${CMAKE_C_COMPILER}). Configure a separate build folder with "
                      "-DCMAKE_C_COMPILER=clang, as tools/run-fuzz.sh does.")
endif()
if(BEVELRIG_SANITIZE)
  message(FATAL_ERROR "BEVELRIG_FUZZ=ON brings its own sanitizers: configure it with "
                      "BEVELRIG_SANITIZE=OFF")
endif()

set(BR_FUZZ_SAN address,undefined)
set(BR_FUZZ_FLAGS -g -O1 -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

add_library(bevelrig_fuzzlib STATIC ${BR_LIB_SRC})
target_include_directories(bevelrig_fuzzlib PUBLIC ${PROJECT_SOURCE_DIR}/include
                           PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(bevelrig_fuzzlib SYSTEM PRIVATE ${INIH_INCLUDE_DIRS}
                           ${CJSON_INCLUDE_DIRS} ${KISSFFT_INCLUDE_DIRS} ${LIBARCHIVE_INCLUDE_DIRS})
target_compile_options(bevelrig_fuzzlib PRIVATE ${BR_WARN} ${BR_FUZZ_FLAGS}
                       -fsanitize=fuzzer-no-link,${BR_FUZZ_SAN})
target_compile_definitions(bevelrig_fuzzlib PUBLIC BEVELRIG_VERSION="${PROJECT_VERSION}"
                           PRIVATE BR_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(bevelrig_fuzzlib PRIVATE PkgConfig::INIH PkgConfig::KISSFFT PkgConfig::LIBARCHIVE
                      PUBLIC PkgConfig::CJSON m)

set(BR_FUZZ_HARNESSES fuzz_scene fuzz_set fuzz_bump fuzz_deviation fuzz_pattern fuzz_shard)
foreach(name ${BR_FUZZ_HARNESSES})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.c)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${BR_WARN} ${BR_FUZZ_FLAGS} -fsanitize=fuzzer,${BR_FUZZ_SAN})
  target_compile_definitions(${name} PRIVATE BR_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${BR_FUZZ_SAN})
  target_link_libraries(${name} PRIVATE bevelrig_fuzzlib)
endforeach()
add_custom_target(fuzz DEPENDS ${BR_FUZZ_HARNESSES})
